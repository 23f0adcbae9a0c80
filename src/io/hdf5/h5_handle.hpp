#pragma once
// A small RAII layer over the HDF5 C API. Every identifier is owned by one Handle and closed by
// the matching H5*close; every failing call becomes a gs::InputError that names the file, the
// object path, what was attempted and the innermost messages of HDF5's error stack. HDF5's own
// printing of errors to stderr is switched off.
//
// Arrays are stored without conversion: doubles as 64-bit little-endian IEEE, integers as
// little-endian two's complement of the same width as in memory, and a read first checks that
// the stored type is exactly that, so a round trip is bitwise.
//
// The Debian HDF5 build is not thread-safe: every entry point of the io layer that touches HDF5
// (checkpoint, snapshot, table) holds lock_library() for its whole duration. Code that uses the
// handles and helpers below directly must hold it too, from before the first handle is made
// until after the last one is gone.

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace gs::io::h5 {

/// Serialises use of the HDF5 library across threads (recursive: entry points nest).
[[nodiscard]] std::unique_lock<std::recursive_mutex> lock_library();

/// File and object path of an HDF5 object, for messages: "run/state.h5: /particles/position".
struct Where {
  std::string file;
  std::string path;
  std::string describe() const;
  Where child(const std::string& name) const;
};

/// Throws InputError "<file>: <path>: <what> (HDF5: <innermost messages>)".
[[noreturn]] void fail(const Where& where, const std::string& what);
/// Throws InputError without HDF5 detail (for checks made by this layer, not by HDF5).
[[noreturn]] void fail_plain(const Where& where, const std::string& what);

/// HDF5 returns a negative hid_t or herr_t on failure.
template <class T>
T check(T result, const Where& where, const char* what) {
  if (result < 0) fail(where, what);
  return result;
}

/// Owns one identifier; moving transfers ownership, destruction closes it.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes and returns HDF5's status; the handle is empty afterwards either way.
  herr_t close();
  /// Closes, ignoring failure (destructors, unwinding).
  void reset() noexcept { (void)close(); }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

Handle dataspace(hid_t id);
Handle property_list(hid_t id);
Handle datatype(hid_t id);

/// A group or dataset: an identifier with a place in a file.
class Object {
 public:
  Object(Handle handle, Where where) : handle_(std::move(handle)), where_(std::move(where)) {}
  hid_t id() const { return handle_.get(); }
  const Where& where() const { return where_; }

 private:
  Handle handle_;
  Where where_;
};

class Dataset : public Object {
 public:
  using Object::Object;
};

class Group : public Object {
 public:
  using Object::Object;
  Group create_group(const std::string& name) const;
  /// Throws InputError "... group is missing" when absent.
  Group open_group(const std::string& name) const;
  Dataset open_dataset(const std::string& name) const;
  /// True when a link of that name exists (group or dataset).
  bool has(const std::string& name) const;
  /// Adds `name` in this group as a second hard link to an existing object (H5MD shares step
  /// and time datasets between elements this way).
  void link(const std::string& name, const Object& target) const;
};

/// Storage formats. `checksummed` pins the HDF5 1.10 file format, whose metadata blocks carry
/// checksums; with Fletcher-32 on every dataset, any corruption of stored bytes is detected on
/// read. `compatible` uses the oldest format able to hold the data, for files other programs
/// (ParaView, older h5py) must open.
enum class Format { checksummed, compatible };

struct ImageCapture;  // the in-memory image of a file being written

class File {
 public:
  File(File&&) noexcept;
  File& operator=(File&&) noexcept;
  ~File();

  /// Starts a new file for writing. It is assembled in memory; close() writes it to `path`
  /// (replacing any file there), so nothing exists at `path` before close() succeeds.
  static File create(const std::string& path, Format format);
  /// Opens an existing file read-only; a missing, truncated or non-HDF5 file throws InputError.
  static File open_read_only(const std::string& path);

  const std::string& path() const { return path_; }
  Group root() const;
  /// Closes the file; a file being written is written out to its path first. Throws InputError
  /// when that fails (the message names the path and the system's reason). A File destroyed
  /// without close() writes nothing.
  void close();

 private:
  File(Handle handle, std::string path, std::unique_ptr<ImageCapture> capture);
  // Declared before handle_, so that the handle (whose closing fills the capture) goes first.
  std::unique_ptr<ImageCapture> capture_;  ///< null for a file opened for reading
  Handle handle_;
  std::string path_;
};

// --- Arrays -----------------------------------------------------------------------------------
// Element types: double, std::int32_t, std::int64_t, std::uint8_t. A dataset of `cols` == 0 is
// one-dimensional (size values.size()); otherwise it is rows x cols with rows = size / cols.
// Non-empty datasets are chunked with Fletcher-32 checksums; empty ones are contiguous.

inline constexpr std::size_t any_rows = static_cast<std::size_t>(-1);

template <class T>
Dataset write_array(const Group& group, const std::string& name, std::span<const T> values,
                    std::size_t cols = 0);

/// Reads a dataset written by write_array; `rows` (unless any_rows) and `cols` must match, and
/// the stored element type must be exactly T's, else InputError.
template <class T>
std::vector<T> read_array(const Group& group, const std::string& name, std::size_t rows = any_rows,
                          std::size_t cols = 0);

/// Several-dimensional variant for H5MD's time-dependent data (frames x rows x cols...).
template <class T>
Dataset write_array_nd(const Group& group, const std::string& name, std::span<const T> values,
                       const std::vector<hsize_t>& dims);
template <class T>
std::vector<T> read_array_nd(const Group& group, const std::string& name,
                             const std::vector<hsize_t>& dims);

/// Vectors of Eigen 3-vectors (gs::Vec3, dem::Vec3i) as N x 3 datasets.
template <class V>
Dataset write_vectors(const Group& group, const std::string& name, const std::vector<V>& values) {
  using Scalar = typename V::Scalar;
  std::vector<Scalar> flat(3 * values.size());
  for (std::size_t k = 0; k < values.size(); ++k)
    for (int c = 0; c < 3; ++c) flat[3 * k + c] = values[k][c];
  return write_array<Scalar>(group, name, flat, 3);
}

template <class V>
std::vector<V> read_vectors(const Group& group, const std::string& name,
                            std::size_t rows = any_rows) {
  using Scalar = typename V::Scalar;
  const std::vector<Scalar> flat = read_array<Scalar>(group, name, rows, 3);
  std::vector<V> values(flat.size() / 3);
  for (std::size_t k = 0; k < values.size(); ++k)
    for (int c = 0; c < 3; ++c) values[k][c] = flat[3 * k + c];
  return values;
}

// --- Attributes -------------------------------------------------------------------------------
// On a group or dataset. Strings are fixed-length (stored in the checksummed object header, not
// in the unchecked global heap that variable-length strings use).

void write_attribute(const Object& object, const std::string& name, double value);
void write_attribute(const Object& object, const std::string& name, std::int64_t value);
void write_attribute(const Object& object, const std::string& name, const std::string& value);
void write_attribute(const Object& object, const std::string& name, const char* value);
void write_attribute(const Object& object, const std::string& name, std::span<const double> values);
void write_attribute(const Object& object, const std::string& name,
                     std::span<const std::int64_t> values);
void write_attribute(const Object& object, const std::string& name,
                     const std::vector<std::string>& values);

bool has_attribute(const Object& object, const std::string& name);
double read_double_attribute(const Object& object, const std::string& name);
std::int64_t read_int_attribute(const Object& object, const std::string& name);
std::string read_string_attribute(const Object& object, const std::string& name);
/// `size` (unless any_rows) is the required number of elements.
std::vector<double> read_double_array_attribute(const Object& object, const std::string& name,
                                                std::size_t size = any_rows);
std::vector<std::int64_t> read_int_array_attribute(const Object& object, const std::string& name,
                                                   std::size_t size = any_rows);
std::vector<std::string> read_string_array_attribute(const Object& object, const std::string& name);

/// Vec3 as a 3-element double attribute.
inline void write_attribute(const Object& object, const std::string& name, const Vec3& v) {
  const double values[3] = {v.x(), v.y(), v.z()};
  write_attribute(object, name, std::span<const double>(values));
}
Vec3 read_vec3_attribute(const Object& object, const std::string& name);

}  // namespace gs::io::h5
