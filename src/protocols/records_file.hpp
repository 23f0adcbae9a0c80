#pragma once
// Results files: an HDF5 file of protocol records (docs/records-format.md) with a versioned
// header, written atomically ("<path>.tmp", fsync, rename) in the checksummed format of
// checkpoints, so a reader sees the previous file or the complete new one.

#include <cstdint>
#include <functional>
#include <string>

#include "io/hdf5/h5_handle.hpp"

namespace gs::protocols {

inline constexpr const char* kRecordsFormat = "grainsweep-records";
/// Root attribute "schema_version"; it changes whenever a record's layout changes meaning.
inline constexpr std::int64_t kRecordsSchemaVersion = 1;

/// Writes the header (format, schema_version, creator, and `content`, a short description such as
/// "protocol prepare") and lets `fill` add the records under the root. Nothing appears at `path`
/// unless all of it succeeds. The HDF5 library lock is held while `fill` runs.
void write_records_file(const std::string& path, const std::string& content,
                        const std::function<void(const io::h5::Group& root)>& fill);

/// Opens `path`, checks the header (InputError naming the file when it is not a records file of
/// this schema version) and lets `read` take the records from the root, under the library lock.
/// Returns the header's `content`.
std::string read_records_file(const std::string& path,
                              const std::function<void(const io::h5::Group& root)>& read);

}  // namespace gs::protocols
