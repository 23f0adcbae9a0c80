#pragma once
// All-or-nothing file output: the content is written under "<path>.tmp", flushed to disk, and
// only then renamed onto `path`. A reader therefore sees either the previous file or the complete
// new one, never a half-written file, even if the writer dies midway (POSIX rename is atomic
// within a file system).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace gs::io {

/// One output of an atomic write: `write(temporary)` must produce the file at `temporary`.
struct AtomicOutput {
  std::string path;
  std::function<void(const std::string& temporary)> write;
};

/// Writes every output to its temporary name, syncs them, then renames them into place in order.
/// On any failure the temporaries are removed, the exception propagates, and the files already
/// at the final paths are untouched (outputs renamed before the failure stay renamed: a rename
/// failure after the first output is the only partial outcome, and it needs a full disk or a
/// vanished directory between two renames in the same directory).
void write_atomically(const std::vector<AtomicOutput>& outputs);

/// Single-file form.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary)>& write);

/// Writes `text` to `path` atomically, as bytes (no newline translation).
void write_text_atomically(const std::string& path, std::string_view text);

/// Moves a finished file at `temporary` onto `path` the way write_atomically does: its data
/// synced to disk first, then the rename, then the directory synced.
void commit_file(const std::string& temporary, const std::string& path);

/// The temporary name used for `path`.
std::string temporary_path(const std::string& path);

}  // namespace gs::io
