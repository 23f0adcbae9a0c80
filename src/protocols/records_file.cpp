#include "protocols/records_file.hpp"

#include "core/error.hpp"
#include "io/atomic_write.hpp"

namespace gs::protocols {

namespace h5 = io::h5;

void write_records_file(const std::string& path, const std::string& content,
                        const std::function<void(const h5::Group& root)>& fill) {
  const auto lock = h5::lock_library();
  io::write_atomically(path, [&](const std::string& temporary) {
    h5::File f = h5::File::create(temporary, h5::Format::checksummed);
    {
      const h5::Group root = f.root();
      h5::write_attribute(root, "format", kRecordsFormat);
      h5::write_attribute(root, "schema_version", kRecordsSchemaVersion);
      h5::write_attribute(root, "creator", "grainsweep");
      h5::write_attribute(root, "content", content);
      fill(root);
    }  // every handle into the file is closed before the file itself
    f.close();
  });
}

std::string read_records_file(const std::string& path,
                              const std::function<void(const h5::Group& root)>& read) {
  const auto lock = h5::lock_library();
  h5::File f = h5::File::open_read_only(path);
  std::string content;
  {
    const h5::Group root = f.root();
    if (!h5::has_attribute(root, "format") ||
        h5::read_string_attribute(root, "format") != kRecordsFormat)
      h5::fail_plain(root.where(), msg("not a grainsweep records file (the root attribute format "
                                       "is missing or is not \"",
                                       kRecordsFormat, "\")"));
    const std::int64_t version = h5::read_int_attribute(root, "schema_version");
    if (version != kRecordsSchemaVersion)
      h5::fail_plain(root.where(), msg("records schema version ", version, "; this build reads ",
                                       kRecordsSchemaVersion, " only (docs/records-format.md)"));
    content = h5::read_string_attribute(root, "content");
    read(root);
  }
  f.close();
  return content;
}

}  // namespace gs::protocols
