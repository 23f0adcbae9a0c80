#include "io/hdf5/h5_handle.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <utility>

#include "core/error.hpp"

namespace gs::io::h5 {

namespace {

// Chunks of at most 1 MiB: large enough for fast I/O, small enough that a reader of one frame
// of a big snapshot does not decompress (or checksum) far more than it asked for.
constexpr std::size_t kChunkBytes = std::size_t(1) << 20;

/// The HDF5 types of each element type the arrays use: as stored (little-endian, whatever the
/// machine) and in memory, and their name for messages.
template <class T>
struct Element;
#define GS_H5_ELEMENT(T, FILE_TYPE, MEMORY_TYPE, NAME) \
  template <>                                          \
  struct Element<T> {                                  \
    static hid_t file() { return FILE_TYPE; }          \
    static hid_t memory() { return MEMORY_TYPE; }      \
    static constexpr const char* name = NAME;          \
  };
GS_H5_ELEMENT(double, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, "64-bit little-endian IEEE floats")
GS_H5_ELEMENT(std::int32_t, H5T_STD_I32LE, H5T_NATIVE_INT32, "32-bit little-endian signed integers")
GS_H5_ELEMENT(std::int64_t, H5T_STD_I64LE, H5T_NATIVE_INT64, "64-bit little-endian signed integers")
GS_H5_ELEMENT(std::uint8_t, H5T_STD_U8LE, H5T_NATIVE_UINT8, "8-bit unsigned integers")
#undef GS_H5_ELEMENT

herr_t collect_error(unsigned, const H5E_error2_t* error, void* data) {
  auto* lines = static_cast<std::vector<std::string>*>(data);
  if (error->desc && *error->desc) lines->emplace_back(error->desc);
  return 0;
}

/// The innermost messages of HDF5's error stack (where the problem was detected), then cleared.
std::string hdf5_detail() {
  std::vector<std::string> lines;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &lines);
  H5Eclear2(H5E_DEFAULT);
  if (lines.empty()) return "";
  // Walking downward ends at the innermost frame; the last two lines say the most.
  std::string out = " (HDF5: " + lines.back();
  if (lines.size() > 1 && lines[lines.size() - 2] != lines.back())
    out += "; " + lines[lines.size() - 2];
  return out + ")";
}

std::string describe_type(hid_t type) {
  const H5T_class_t type_class = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  const char* name = "data";
  switch (type_class) {
    case H5T_INTEGER:
      name = "integers";
      break;
    case H5T_FLOAT:
      name = "floats";
      break;
    case H5T_STRING:
      name = "strings";
      break;
    case H5T_COMPOUND:
      name = "compound records";
      break;
    default:
      break;
  }
  const char* order = H5Tget_order(type) == H5T_ORDER_BE ? " big-endian" : "";
  return msg(size * 8, "-bit", order, " ", name);
}

std::string describe_dims(const std::vector<hsize_t>& dims) {
  if (dims.empty()) return "a scalar";
  std::string out;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (k) out += " x ";
    out += dims[k] == hsize_t(any_rows) ? std::string("any") : std::to_string(dims[k]);
  }
  return out;
}

Handle open_attribute(const Object& object, const std::string& name, Where& where) {
  where = object.where();
  where.path += "@" + name;
  if (!has_attribute(object, name)) fail_plain(where, "the attribute is missing");
  return Handle(check(H5Aopen(object.id(), name.c_str(), H5P_DEFAULT), where, "cannot open"),
                H5Aclose);
}

/// Shape of an attribute: empty for a scalar, {n} for a 1-D array.
std::vector<hsize_t> attribute_dims(hid_t attribute, const Where& where) {
  const Handle space = dataspace(check(H5Aget_space(attribute), where, "cannot read the shape"));
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), where, "cannot read the shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), where,
        "cannot read the shape");
  return dims;
}

void require_type(hid_t object_type, hid_t expected, const char* expected_name,
                  const Where& where) {
  if (check(H5Tequal(object_type, expected), where, "cannot compare the stored type") <= 0)
    fail_plain(where, msg("stored as ", describe_type(object_type), ", expected ", expected_name));
}

template <class T>
void write_numeric_attribute(const Object& object, const std::string& name, const T* values,
                             const std::vector<hsize_t>& dims) {
  Where where = object.where();
  where.path += "@" + name;
  if (has_attribute(object, name))
    check(H5Adelete(object.id(), name.c_str()), where, "cannot replace the attribute");
  const Handle space =
      dataspace(check(dims.empty() ? H5Screate(H5S_SCALAR)
                                   : H5Screate_simple(int(dims.size()), dims.data(), nullptr),
                      where, "cannot create the dataspace"));
  const Handle attribute(check(H5Acreate2(object.id(), name.c_str(), Element<T>::file(),
                                          space.get(), H5P_DEFAULT, H5P_DEFAULT),
                               where, "cannot create the attribute"),
                         H5Aclose);
  check(H5Awrite(attribute.get(), Element<T>::memory(), values), where,
        "cannot write the attribute");
}

template <class T>
std::vector<T> read_numeric_attribute(const Object& object, const std::string& name, bool scalar,
                                      std::size_t size) {
  Where where;
  const Handle attribute = open_attribute(object, name, where);
  const Handle type = datatype(check(H5Aget_type(attribute.get()), where, "cannot read the type"));
  require_type(type.get(), Element<T>::file(), Element<T>::name, where);
  const std::vector<hsize_t> dims = attribute_dims(attribute.get(), where);
  if (scalar && !dims.empty())
    fail_plain(where, msg("has shape ", describe_dims(dims), ", expected a scalar"));
  if (!scalar && (dims.size() != 1 || (size != any_rows && dims[0] != size)))
    fail_plain(where, msg("has shape ", describe_dims(dims), ", expected ",
                          size == any_rows ? std::string("a 1-D array") : msg(size, " values")));
  std::vector<T> values(dims.empty() ? 1 : dims[0]);
  if (!values.empty())
    check(H5Aread(attribute.get(), Element<T>::memory(), values.data()), where,
          "cannot read the attribute");
  return values;
}

Handle fixed_string_type(std::size_t length, const Where& where) {
  Handle type = datatype(check(H5Tcopy(H5T_C_S1), where, "cannot create a string type"));
  check(H5Tset_size(type.get(), length + 1), where, "cannot size the string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), where, "cannot set string padding");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), where, "cannot set the character set");
  return type;
}

/// Reads fixed-length strings (count of them) from an attribute of string type.
std::vector<std::string> read_strings(const Object& object, const std::string& name, bool scalar) {
  Where where;
  const Handle attribute = open_attribute(object, name, where);
  const Handle type = datatype(check(H5Aget_type(attribute.get()), where, "cannot read the type"));
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail_plain(where, msg("stored as ", describe_type(type.get()), ", expected a string"));
  if (check(H5Tis_variable_str(type.get()), where, "cannot read the string type") > 0)
    fail_plain(where, "is a variable-length string; this reader expects fixed-length strings");
  const std::vector<hsize_t> dims = attribute_dims(attribute.get(), where);
  if (scalar != dims.empty() || dims.size() > 1)
    fail_plain(where, msg("has shape ", describe_dims(dims), ", expected ",
                          scalar ? "a scalar" : "a 1-D array"));
  const std::size_t count = dims.empty() ? 1 : dims[0];
  const std::size_t width = H5Tget_size(type.get());
  std::vector<char> buffer(count * width + 1, '\0');
  if (count > 0)
    check(H5Aread(attribute.get(), type.get(), buffer.data()), where, "cannot read the attribute");
  std::vector<std::string> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    const char* begin = buffer.data() + k * width;
    out[k].assign(begin, strnlen(begin, width));
  }
  return out;
}

void write_file_bytes(const std::string& path, const std::vector<char>& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw InputError(msg(path, ": cannot create the file: ", std::strerror(errno)));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw InputError(msg(path, ": cannot write the file (", done, " of ", bytes.size(),
                           " bytes written): ", std::strerror(error)));
    }
    done += std::size_t(n);
  }
  if (::close(fd) != 0)
    throw InputError(msg(path, ": cannot finish writing the file: ", std::strerror(errno)));
}

}  // namespace

std::unique_lock<std::recursive_mutex> lock_library() {
  static std::recursive_mutex mutex;
  std::unique_lock<std::recursive_mutex> lock(mutex);
  // thread_local: HDF5 keeps one error stack per thread, so each thread silences its own.
  thread_local const bool silenced = [] {
    // Errors reach the user as exceptions with the stack's text; HDF5's own dump would repeat
    // them on stderr, unasked.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
  return lock;
}

std::string Where::describe() const {
  return path.empty() ? file : file + ": " + path;
}

Where Where::child(const std::string& name) const {
  return Where{file, (path.empty() || path == "/") ? "/" + name : path + "/" + name};
}

void fail(const Where& where, const std::string& what) {
  throw InputError(where.describe() + ": " + what + hdf5_detail());
}

void fail_plain(const Where& where, const std::string& what) {
  H5Eclear2(H5E_DEFAULT);
  throw InputError(where.describe() + ": " + what);
}

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    closer_ = other.closer_;
  }
  return *this;
}

herr_t Handle::close() {
  if (id_ < 0 || !closer_) return 0;
  const herr_t status = closer_(id_);
  id_ = H5I_INVALID_HID;
  return status;
}

Handle dataspace(hid_t id) {
  return Handle(id, H5Sclose);
}
Handle property_list(hid_t id) {
  return Handle(id, H5Pclose);
}
Handle datatype(hid_t id) {
  return Handle(id, H5Tclose);
}

Group Group::create_group(const std::string& name) const {
  Where w = where().child(name);
  const Handle creation =
      property_list(check(H5Pcreate(H5P_GROUP_CREATE), w, "cannot create a property list"));
  check(H5Pset_obj_track_times(creation.get(), false), w, "cannot turn time tracking off");
  return Group(
      Handle(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, creation.get(), H5P_DEFAULT), w,
                   "cannot create the group"),
             H5Gclose),
      w);
}

Group Group::open_group(const std::string& name) const {
  Where w = where().child(name);
  if (!has(name)) fail_plain(w, "the group is missing");
  return Group(Handle(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), w, "cannot open the group"),
                      H5Gclose),
               w);
}

Dataset Group::open_dataset(const std::string& name) const {
  Where w = where().child(name);
  if (!has(name)) fail_plain(w, "the dataset is missing");
  return Dataset(
      Handle(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), w, "cannot open the dataset"),
             H5Dclose),
      w);
}

bool Group::has(const std::string& name) const {
  return check(H5Lexists(id(), name.c_str(), H5P_DEFAULT), where().child(name),
               "cannot look the name up") > 0;
}

void Group::link(const std::string& name, const Object& target) const {
  check(H5Olink(target.id(), id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), where().child(name),
        msg("cannot link to ", target.where().path).c_str());
}

/// Receives the core driver's memory through HDF5's file-image callbacks, and keeps a copy of
/// the final image when the file is closed (after HDF5 has written its last metadata).
struct ImageCapture {
  std::vector<char> image;
  std::size_t size = 0;  ///< of the driver's current buffer
  bool closed = false;
};

namespace {

void* image_malloc(std::size_t size, H5FD_file_image_op_t, void* udata) {
  static_cast<ImageCapture*>(udata)->size = size;
  return std::malloc(size);
}
void* image_memcpy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(dest, src, size);
}
void* image_realloc(void* ptr, std::size_t size, H5FD_file_image_op_t, void* udata) {
  void* grown = std::realloc(ptr, size);
  if (grown) static_cast<ImageCapture*>(udata)->size = size;
  return grown;
}
herr_t image_free(void* ptr, H5FD_file_image_op_t op, void* udata) {
  auto* capture = static_cast<ImageCapture*>(udata);
  if (op == H5FD_FILE_IMAGE_OP_FILE_CLOSE && ptr) {
    const char* bytes = static_cast<const char*>(ptr);
    capture->image.assign(bytes, bytes + capture->size);
    capture->closed = true;
  }
  std::free(ptr);
  return 0;
}
// The capture belongs to the File; HDF5's copies of the property list share it.
void* image_udata_copy(void* udata) {
  return udata;
}
herr_t image_udata_free(void*) {
  return 0;
}

std::uint64_t little_endian_u64(const std::vector<char>& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int k = 7; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
  return v;
}

/// The file's length as its superblock records it ("end of file address", HDF5 file format
/// specification, section II.A): the driver's buffer is longer, in steps of its increment.
/// Falls back to the whole buffer (a longer file is still valid) if the layout is unexpected.
std::size_t recorded_length(const std::vector<char>& image) {
  static const char signature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  if (image.size() < 48 || std::memcmp(image.data(), signature, 8) != 0) return image.size();
  const int version = image[8];
  std::size_t offset_size = 0, eof_at = 0;
  if (version == 0 || version == 1) {
    offset_size = static_cast<unsigned char>(image[13]);
    eof_at = version == 0 ? 40 : 44;  // version 1 adds 4 bytes (indexed storage K, reserved)
  } else if (version == 2 || version == 3) {
    offset_size = static_cast<unsigned char>(image[9]);
    eof_at = 28;
  }
  if (offset_size != 8 || eof_at == 0) return image.size();
  const std::uint64_t eof = little_endian_u64(image, eof_at);
  return eof > 0 && eof <= image.size() ? std::size_t(eof) : image.size();
}

}  // namespace

File::File(Handle handle, std::string path, std::unique_ptr<ImageCapture> capture)
    : capture_(std::move(capture)), handle_(std::move(handle)), path_(std::move(path)) {}
File::File(File&&) noexcept = default;
File& File::operator=(File&&) noexcept = default;
File::~File() = default;

File File::create(const std::string& path, Format format) {
  const Where where{path, ""};
  const Handle access =
      property_list(check(H5Pcreate(H5P_FILE_ACCESS), where, "cannot create an access list"));
  // Closing the file closes whatever is still open in it, so close() really ends the writing.
  check(H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG), where, "cannot set close degree");
  // Built in memory and written out by close(): when HDF5 itself meets a write error (a full
  // disk), HDF5 1.10 keeps the half-closed file open and crashes at exit closing it again. With
  // the core driver HDF5 never writes to disk; the one write is ours, and its errors are clean.
  // (H5Fget_file_image is no alternative: in 1.10.8 its copy of a version-3 superblock carries a
  // stale checksum. The image is taken when HDF5 frees it at close instead.)
  auto capture = std::make_unique<ImageCapture>();
  check(H5Pset_fapl_core(access.get(), kChunkBytes, false), where,
        "cannot select the in-memory driver");
  H5FD_file_image_callbacks_t callbacks = {image_malloc, image_memcpy,     image_realloc,
                                           image_free,   image_udata_copy, image_udata_free,
                                           capture.get()};
  check(H5Pset_file_image_callbacks(access.get(), &callbacks), where,
        "cannot install the file image callbacks");
  if (format == Format::checksummed)
    check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V110, H5F_LIBVER_V110), where,
          "cannot select the HDF5 1.10 file format");
  // No modification times in object headers: the same content gives the same bytes.
  const Handle creation =
      property_list(check(H5Pcreate(H5P_FILE_CREATE), where, "cannot create a creation list"));
  check(H5Pset_obj_track_times(creation.get(), false), where, "cannot turn time tracking off");
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, creation.get(), access.get());
  return File(Handle(check(id, where, "cannot create the file"), H5Fclose), path,
              std::move(capture));
}

File File::open_read_only(const std::string& path) {
  const Where where{path, ""};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail_plain(where, "the file does not exist or is not a regular file");
  const Handle access =
      property_list(check(H5Pcreate(H5P_FILE_ACCESS), where, "cannot create an access list"));
  check(H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG), where, "cannot set close degree");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get());
  return File(
      Handle(check(id, where, "cannot open the file as HDF5 (truncated, corrupt or not HDF5)"),
             H5Fclose),
      path, nullptr);
}

Group File::root() const {
  const Where where{path_, "/"};
  return Group(
      Handle(check(H5Gopen2(handle_.get(), "/", H5P_DEFAULT), where, "cannot open the root group"),
             H5Gclose),
      where);
}

void File::close() {
  const Where where{path_, ""};
  if (!handle_.valid()) return;
  check(handle_.close(), where, "cannot close the file");
  if (!capture_) return;
  if (!capture_->closed) fail_plain(where, "HDF5 released no file image at close");
  std::vector<char> image = std::move(capture_->image);
  image.resize(recorded_length(image));
  write_file_bytes(path_, image);
}

template <class T>
Dataset write_array_nd(const Group& group, const std::string& name, std::span<const T> values,
                       const std::vector<hsize_t>& dims) {
  const Where where = group.where().child(name);
  const std::size_t count =
      std::accumulate(dims.begin(), dims.end(), std::size_t(1), std::multiplies<>());
  GS_ASSERT(!dims.empty() && count == values.size(), "dataset ", where.describe());
  const Handle space = dataspace(check(H5Screate_simple(int(dims.size()), dims.data(), nullptr),
                                       where, "cannot create the dataspace"));
  const Handle create =
      property_list(check(H5Pcreate(H5P_DATASET_CREATE), where, "cannot create a property list"));
  check(H5Pset_obj_track_times(create.get(), false), where, "cannot turn time tracking off");
  if (count > 0) {
    // Chunked storage is what allows the Fletcher-32 filter: a checksum per chunk that the
    // reader verifies, so a flipped bit in the data is an error instead of a wrong number.
    std::vector<hsize_t> chunk = dims;
    const std::size_t row_bytes = count / dims[0] * sizeof(T);
    chunk[0] = std::clamp<hsize_t>(kChunkBytes / row_bytes, 1, dims[0]);
    check(H5Pset_chunk(create.get(), int(chunk.size()), chunk.data()), where,
          "cannot set the chunk size");
    check(H5Pset_fletcher32(create.get()), where, "cannot enable checksums");
  }
  Dataset dataset(Handle(check(H5Dcreate2(group.id(), name.c_str(), Element<T>::file(), space.get(),
                                          H5P_DEFAULT, create.get(), H5P_DEFAULT),
                               where, "cannot create the dataset"),
                         H5Dclose),
                  where);
  if (count > 0)
    check(
        H5Dwrite(dataset.id(), Element<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
        where, "cannot write the dataset");
  return dataset;
}

template <class T>
std::vector<T> read_array_nd(const Group& group, const std::string& name,
                             const std::vector<hsize_t>& expected) {
  const Dataset dataset = group.open_dataset(name);
  const Where& where = dataset.where();
  const Handle type = datatype(check(H5Dget_type(dataset.id()), where, "cannot read the type"));
  require_type(type.get(), Element<T>::file(), Element<T>::name, where);
  const Handle space = dataspace(check(H5Dget_space(dataset.id()), where, "cannot read the shape"));
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), where, "cannot read the shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), where,
        "cannot read the shape");
  bool match = dims.size() == expected.size();
  for (std::size_t k = 0; match && k < dims.size(); ++k)
    match = expected[k] == hsize_t(any_rows) || expected[k] == dims[k];
  if (!match)
    fail_plain(where, msg("has shape ", describe_dims(dims), ", expected ",
                          expected.size() == 1 && expected[0] == hsize_t(any_rows)
                              ? std::string("a 1-D array")
                              : describe_dims(expected)));
  const std::size_t count =
      std::accumulate(dims.begin(), dims.end(), std::size_t(1), std::multiplies<>());
  std::vector<T> values(count);
  if (count > 0)
    check(H5Dread(dataset.id(), Element<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          where, "cannot read the dataset");
  return values;
}

template <class T>
Dataset write_array(const Group& group, const std::string& name, std::span<const T> values,
                    std::size_t cols) {
  if (cols == 0) return write_array_nd<T>(group, name, values, {hsize_t(values.size())});
  GS_ASSERT(values.size() % cols == 0, "dataset ", name, ": ", values.size(), " values in rows of ",
            cols);
  return write_array_nd<T>(group, name, values, {hsize_t(values.size() / cols), hsize_t(cols)});
}

template <class T>
std::vector<T> read_array(const Group& group, const std::string& name, std::size_t rows,
                          std::size_t cols) {
  if (cols == 0) return read_array_nd<T>(group, name, {hsize_t(rows)});
  return read_array_nd<T>(group, name, {hsize_t(rows), hsize_t(cols)});
}

#define GS_H5_INSTANTIATE(T)                                                               \
  template Dataset write_array<T>(const Group&, const std::string&, std::span<const T>,    \
                                  std::size_t);                                            \
  template std::vector<T> read_array<T>(const Group&, const std::string&, std::size_t,     \
                                        std::size_t);                                      \
  template Dataset write_array_nd<T>(const Group&, const std::string&, std::span<const T>, \
                                     const std::vector<hsize_t>&);                         \
  template std::vector<T> read_array_nd<T>(const Group&, const std::string&,               \
                                           const std::vector<hsize_t>&);
GS_H5_INSTANTIATE(double)
GS_H5_INSTANTIATE(std::int32_t)
GS_H5_INSTANTIATE(std::int64_t)
GS_H5_INSTANTIATE(std::uint8_t)
#undef GS_H5_INSTANTIATE

void write_attribute(const Object& object, const std::string& name, double value) {
  write_numeric_attribute<double>(object, name, &value, {});
}

void write_attribute(const Object& object, const std::string& name, std::int64_t value) {
  write_numeric_attribute<std::int64_t>(object, name, &value, {});
}

void write_attribute(const Object& object, const std::string& name,
                     std::span<const double> values) {
  write_numeric_attribute<double>(object, name, values.data(), {hsize_t(values.size())});
}

void write_attribute(const Object& object, const std::string& name,
                     std::span<const std::int64_t> values) {
  write_numeric_attribute<std::int64_t>(object, name, values.data(), {hsize_t(values.size())});
}

void write_attribute(const Object& object, const std::string& name, const char* value) {
  write_attribute(object, name, std::string(value));
}

void write_attribute(const Object& object, const std::string& name, const std::string& value) {
  Where where = object.where();
  where.path += "@" + name;
  if (has_attribute(object, name))
    check(H5Adelete(object.id(), name.c_str()), where, "cannot replace the attribute");
  const Handle type = fixed_string_type(value.size(), where);
  const Handle space = dataspace(check(H5Screate(H5S_SCALAR), where, "cannot create dataspace"));
  const Handle attribute(check(H5Acreate2(object.id(), name.c_str(), type.get(), space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT),
                               where, "cannot create the attribute"),
                         H5Aclose);
  std::vector<char> buffer(value.begin(), value.end());
  buffer.push_back('\0');
  check(H5Awrite(attribute.get(), type.get(), buffer.data()), where, "cannot write the attribute");
}

void write_attribute(const Object& object, const std::string& name,
                     const std::vector<std::string>& values) {
  Where where = object.where();
  where.path += "@" + name;
  if (has_attribute(object, name))
    check(H5Adelete(object.id(), name.c_str()), where, "cannot replace the attribute");
  std::size_t width = 0;
  for (const std::string& v : values) width = std::max(width, v.size());
  const Handle type = fixed_string_type(width, where);
  const hsize_t count = values.size();
  const Handle space =
      dataspace(check(H5Screate_simple(1, &count, nullptr), where, "cannot create dataspace"));
  const Handle attribute(check(H5Acreate2(object.id(), name.c_str(), type.get(), space.get(),
                                          H5P_DEFAULT, H5P_DEFAULT),
                               where, "cannot create the attribute"),
                         H5Aclose);
  std::vector<char> buffer(values.size() * (width + 1), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::copy(values[k].begin(), values[k].end(), buffer.begin() + k * (width + 1));
  if (!values.empty())
    check(H5Awrite(attribute.get(), type.get(), buffer.data()), where,
          "cannot write the attribute");
}

bool has_attribute(const Object& object, const std::string& name) {
  Where where = object.where();
  where.path += "@" + name;
  return check(H5Aexists(object.id(), name.c_str()), where, "cannot look the attribute up") > 0;
}

double read_double_attribute(const Object& object, const std::string& name) {
  return read_numeric_attribute<double>(object, name, true, 1).front();
}

std::int64_t read_int_attribute(const Object& object, const std::string& name) {
  return read_numeric_attribute<std::int64_t>(object, name, true, 1).front();
}

std::string read_string_attribute(const Object& object, const std::string& name) {
  return read_strings(object, name, true).front();
}

std::vector<double> read_double_array_attribute(const Object& object, const std::string& name,
                                                std::size_t size) {
  return read_numeric_attribute<double>(object, name, false, size);
}

std::vector<std::int64_t> read_int_array_attribute(const Object& object, const std::string& name,
                                                   std::size_t size) {
  return read_numeric_attribute<std::int64_t>(object, name, false, size);
}

std::vector<std::string> read_string_array_attribute(const Object& object,
                                                     const std::string& name) {
  return read_strings(object, name, false);
}

Vec3 read_vec3_attribute(const Object& object, const std::string& name) {
  const std::vector<double> v = read_double_array_attribute(object, name, 3);
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace gs::io::h5
