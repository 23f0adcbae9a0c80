#pragma once
// Checks of command-line values, run by CLI11 while it parses, so that nothing starts before
// every option is known to be valid. A failed check reads
// "--stress: found -1, expected a confining stress in (0, 1e+10] Pa"; main() reports it as an
// input error (exit status 2).

#include <CLI/CLI.hpp>

#include <string>

namespace gs::cli {

/// A finite number in [min, max] (or (min, max] with `open_min`); NaN and infinities refused.
/// `what` names the quantity and `unit` its unit, for the message.
CLI::Validator real_in(double min, double max, const std::string& what, const std::string& unit,
                       bool open_min = false);
/// A finite number above 0 and at most `max`.
CLI::Validator positive_real(const std::string& what, const std::string& unit, double max = 1e300);
/// An integer in [min, max] (written without fraction or exponent).
CLI::Validator integer_in(long long min, long long max, const std::string& what);
/// 1 to max_worker_threads() (core/threads.hpp).
CLI::Validator thread_count();
/// An existing regular file (a directory or a missing path is named in the message).
CLI::Validator input_file();
/// A file the command can create: its directory exists and is writable, and the path is not a
/// directory. Checked before any work starts, so a long run cannot fail at its last write.
CLI::Validator output_file();
/// A directory the command may create: not an existing file, and its nearest existing parent
/// is a writable directory.
CLI::Validator output_directory();
/// The same check for a path the command derives from other options (e.g. the records file
/// beside a sample): throws InputError naming `option` when `path` cannot be written.
void require_output_file(const std::string& path, const std::string& option);

}  // namespace gs::cli
