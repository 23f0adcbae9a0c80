#include "cli/option_checks.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "core/threads.hpp"

namespace gs::cli {

namespace {

namespace fs = std::filesystem;

/// 1e+10 rather than 10000000000: the ranges are round numbers.
std::string short_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

std::string range_text(double min, double max, bool open_min) {
  return msg(open_min ? "(" : "[", short_text(min), ", ", short_text(max), "]");
}

/// Parses the whole text as a double; false if any character is left or nothing was read.
bool parse_real(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

/// "found TEXT, expected EXPECTED" unless the whole text is an integer in [min, max].
std::string integer_problem(const std::string& text, long long min, long long max,
                            const std::string& expected) {
  long long x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || x < min || x > max)
    return msg("found ", text, ", expected ", expected);
  return "";
}

}  // namespace

CLI::Validator real_in(double min, double max, const std::string& what, const std::string& unit,
                       bool open_min) {
  const std::string expected =
      msg(what, " in ", range_text(min, max, open_min), unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double x = 0;
        if (!parse_real(text, x)) return msg("found \"", text, "\", expected a number: ", expected);
        const bool in_range = std::isfinite(x) && (open_min ? x > min : x >= min) && x <= max;
        return in_range ? std::string() : msg("found ", text, ", expected ", expected);
      },
      expected);
}

CLI::Validator positive_real(const std::string& what, const std::string& unit, double max) {
  return real_in(0, max, what, unit, true);
}

CLI::Validator integer_in(long long min, long long max, const std::string& what) {
  const std::string expected = msg(what, ": an integer in [", min, ", ", max, "]");
  return CLI::Validator(
      [=](std::string& text) { return integer_problem(text, min, max, expected); }, expected);
}

CLI::Validator thread_count() {
  const int max = max_worker_threads();
  const std::string expected = msg("a thread count in [1, ", max, "] (4 x the ", hardware_threads(),
                                   " hardware threads of this machine)");
  return CLI::Validator([=](std::string& text) { return integer_problem(text, 1, max, expected); },
                        expected);
}

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        std::error_code ec;
        const fs::file_status st = fs::status(path, ec);
        if (!fs::exists(st)) return msg(path, ": no such file");
        if (fs::is_directory(st)) return msg(path, " is a directory, expected a file");
        if (::access(path.c_str(), R_OK) != 0) return msg(path, ": the file is not readable");
        return "";
      },
      "FILE");
}

namespace {

std::string output_file_problem(const std::string& path) {
  if (path.empty()) return "found an empty path, expected a file name";
  std::error_code ec;
  if (fs::is_directory(path, ec))
    return msg(path, " is a directory, expected a file name to write");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    return msg(path, ": the directory ", dir.string(),
               " does not exist (create it first: nothing was run)");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return msg(path, ": the directory ", dir.string(), " is not writable");
  return "";
}

}  // namespace

CLI::Validator output_file() {
  return CLI::Validator([](std::string& path) { return output_file_problem(path); }, "FILE");
}

CLI::Validator output_directory() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (path.empty()) return "found an empty path, expected a directory";
        std::error_code ec;
        fs::path at = fs::absolute(path, ec);
        if (fs::exists(at, ec) && !fs::is_directory(at, ec))
          return msg(path, " is a file, expected a directory");
        while (!at.empty() && !fs::exists(at, ec)) at = at.parent_path();
        if (!fs::is_directory(at, ec) || ::access(at.c_str(), W_OK | X_OK) != 0)
          return msg(path, ": cannot be created (", at.string(), " is not a writable directory)");
        return "";
      },
      "DIR");
}

void require_output_file(const std::string& path, const std::string& option) {
  const std::string problem = output_file_problem(path);
  if (!problem.empty()) throw InputError(msg(option, ": ", problem));
}

}  // namespace gs::cli
