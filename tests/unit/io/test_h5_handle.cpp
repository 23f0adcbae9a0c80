// The RAII layer: exact round trips of every element type and shape, stored types checked with
// the C API, errors naming file and object, and HDF5's own error printing switched off.

#include "io/hdf5/h5_handle.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using test::same_bytes;
using test::ScratchDir;

/// Doubles that a text or converting format would not keep: signed zero, a denormal, the
/// extremes, infinities, NaNs with payloads, and values with all 53 bits in use.
std::vector<double> awkward_doubles() {
  return {0.0,
          -0.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::min(),
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          std::bit_cast<double>(0x7ff8000000000123ULL),
          std::bit_cast<double>(0xfff4000000000001ULL),
          0.1,
          1.0 / 3.0,
          std::nextafter(1.0, 2.0)};
}

TEST(H5Handle, ArraysRoundTripBitwise) {
  ScratchDir dir("h5_arrays");
  const std::string path = dir.file("arrays.h5");
  const std::vector<double> d = awkward_doubles();
  const std::vector<std::int32_t> i32 = {std::numeric_limits<std::int32_t>::min(), -1, 0, 1,
                                         std::numeric_limits<std::int32_t>::max()};
  const std::vector<std::int64_t> i64 = {std::numeric_limits<std::int64_t>::min(), -1, 0,
                                         9007199254740993LL,
                                         std::numeric_limits<std::int64_t>::max()};
  std::vector<std::uint8_t> u8(256);
  for (int k = 0; k < 256; ++k) u8[k] = std::uint8_t(k);
  std::vector<Vec3> vectors;
  for (std::size_t k = 0; k + 2 < d.size(); ++k) vectors.emplace_back(d[k], d[k + 1], d[k + 2]);
  std::vector<dem::Vec3i> images = {dem::Vec3i(-3, 0, 7), dem::Vec3i(2147483647, -2147483647, 1)};
  {
    const auto lock = h5::lock_library();
    h5::File f = h5::File::create(path, h5::Format::checksummed);
    const h5::Group g = f.root().create_group("g");
    h5::write_array<double>(g, "d", d);
    h5::write_array<std::int32_t>(g, "i32", i32);
    h5::write_array<std::int64_t>(g, "i64", i64);
    h5::write_array<std::uint8_t>(g, "u8", u8);
    h5::write_array<double>(g, "matrix", std::span<const double>(d.data(), 12), 4);
    h5::write_vectors(g, "vectors", vectors);
    h5::write_vectors(g, "images", images);
    h5::write_array<double>(g, "empty", std::vector<double>{});
    h5::write_vectors(g, "empty_vectors", std::vector<Vec3>{});
    f.close();
  }
  const auto lock = h5::lock_library();
  h5::File f = h5::File::open_read_only(path);
  const h5::Group g = f.root().open_group("g");
  EXPECT_TRUE(same_bytes(h5::read_array<double>(g, "d", d.size()), d));
  EXPECT_TRUE(same_bytes(h5::read_array<std::int32_t>(g, "i32"), i32));
  EXPECT_TRUE(same_bytes(h5::read_array<std::int64_t>(g, "i64"), i64));
  EXPECT_TRUE(same_bytes(h5::read_array<std::uint8_t>(g, "u8"), u8));
  EXPECT_TRUE(same_bytes(h5::read_array<double>(g, "matrix", 3, 4),
                         std::vector<double>(d.begin(), d.begin() + 12)));
  EXPECT_TRUE(same_bytes(h5::read_vectors<Vec3>(g, "vectors", vectors.size()), vectors));
  EXPECT_TRUE(same_bytes(h5::read_vectors<dem::Vec3i>(g, "images"), images));
  EXPECT_TRUE(h5::read_array<double>(g, "empty", 0).empty());
  EXPECT_TRUE(h5::read_vectors<Vec3>(g, "empty_vectors", 0).empty());
}

TEST(H5Handle, StoredTypesAreLittleEndianWithChecksums) {
  ScratchDir dir("h5_types");
  const std::string path = dir.file("types.h5");
  const auto lock = h5::lock_library();
  {
    h5::File f = h5::File::create(path, h5::Format::checksummed);
    const h5::Group root = f.root();
    h5::write_array<double>(root, "d", std::vector<double>{1, 2, 3});
    h5::write_array<std::int32_t>(root, "i", std::vector<std::int32_t>{1});
    f.close();
  }
  // Read back with the bare C API: the file type, not a converted one, is what is stored.
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "d", H5P_DEFAULT);
  const hid_t type = H5Dget_type(d);
  EXPECT_GT(H5Tequal(type, H5T_IEEE_F64LE), 0);
  const hid_t create = H5Dget_create_plist(d);
  bool fletcher = false;
  for (int k = 0; k < H5Pget_nfilters(create); ++k) {
    unsigned flags = 0;
    std::size_t n = 0;
    fletcher |= H5Pget_filter2(create, unsigned(k), &flags, &n, nullptr, 0, nullptr, nullptr) ==
                H5Z_FILTER_FLETCHER32;
  }
  EXPECT_TRUE(fletcher);
  H5Pclose(create);
  H5Tclose(type);
  H5Dclose(d);
  const hid_t di = H5Dopen2(f, "i", H5P_DEFAULT);
  const hid_t itype = H5Dget_type(di);
  EXPECT_GT(H5Tequal(itype, H5T_STD_I32LE), 0);
  H5Tclose(itype);
  H5Dclose(di);
  H5Fclose(f);
}

TEST(H5Handle, AttributesRoundTrip) {
  ScratchDir dir("h5_attributes");
  const std::string path = dir.file("attributes.h5");
  const auto lock = h5::lock_library();
  const std::string utf8 =
      "\xce\xbc"
      "m and \"quotes\"";
  {
    h5::File f = h5::File::create(path, h5::Format::checksummed);
    const h5::Group g = f.root();
    h5::write_attribute(g, "d", -0.0);
    h5::write_attribute(g, "nan", std::bit_cast<double>(0x7ff8000000000123ULL));
    h5::write_attribute(g, "i", std::numeric_limits<std::int64_t>::min());
    h5::write_attribute(g, "s", utf8);
    h5::write_attribute(g, "empty", "");
    h5::write_attribute(g, "v", Vec3(1.0 / 3.0, -2.5, 1e-300));
    const std::int64_t ints[2] = {1, 1};
    h5::write_attribute(g, "ints", std::span<const std::int64_t>(ints));
    h5::write_attribute(g, "strings", std::vector<std::string>{"periodic", "none", ""});
    h5::write_attribute(g, "replaced", 1.0);
    h5::write_attribute(g, "replaced", "now a string");
    f.close();
  }
  h5::File f = h5::File::open_read_only(path);
  const h5::Group g = f.root();
  EXPECT_TRUE(same_bytes(h5::read_double_attribute(g, "d"), -0.0));
  EXPECT_TRUE(same_bytes(h5::read_double_attribute(g, "nan"),
                         std::bit_cast<double>(0x7ff8000000000123ULL)));
  EXPECT_EQ(h5::read_int_attribute(g, "i"), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(h5::read_string_attribute(g, "s"), utf8);
  EXPECT_EQ(h5::read_string_attribute(g, "empty"), "");
  EXPECT_TRUE(same_bytes(h5::read_vec3_attribute(g, "v"), Vec3(1.0 / 3.0, -2.5, 1e-300)));
  EXPECT_EQ(h5::read_int_array_attribute(g, "ints", 2), (std::vector<std::int64_t>{1, 1}));
  EXPECT_EQ(h5::read_string_array_attribute(g, "strings"),
            (std::vector<std::string>{"periodic", "none", ""}));
  EXPECT_EQ(h5::read_string_attribute(g, "replaced"), "now a string");
  EXPECT_FALSE(h5::has_attribute(g, "absent"));
}

TEST(H5Handle, ErrorsNameFileAndObject) {
  ScratchDir dir("h5_errors");
  const std::string path = dir.file("errors.h5");
  const auto lock = h5::lock_library();
  {
    h5::File f = h5::File::create(path, h5::Format::checksummed);
    const h5::Group g = f.root().create_group("group");
    h5::write_array<double>(g, "values", std::vector<double>{1, 2, 3, 4, 5, 6}, 3);
    h5::write_attribute(g, "count", std::int64_t(2));
    f.close();
  }
  h5::File f = h5::File::open_read_only(path);
  const h5::Group g = f.root().open_group("group");
  auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(message_of([&] { h5::read_array<std::int64_t>(g, "values", h5::any_rows, 3); }),
            path +
                ": /group/values: stored as 64-bit floats, expected 64-bit little-endian "
                "signed integers");
  EXPECT_EQ(message_of([&] { h5::read_array<double>(g, "values", 2, 4); }),
            path + ": /group/values: has shape 2 x 3, expected 2 x 4");
  EXPECT_EQ(message_of([&] { h5::read_array<double>(g, "values"); }),
            path + ": /group/values: has shape 2 x 3, expected a 1-D array");
  EXPECT_EQ(message_of([&] { h5::read_array<double>(g, "absent"); }),
            path + ": /group/absent: the dataset is missing");
  EXPECT_EQ(message_of([&] { f.root().open_group("nothing"); }),
            path + ": /nothing: the group is missing");
  EXPECT_EQ(message_of([&] { h5::read_double_attribute(g, "count"); }),
            path +
                ": /group@count: stored as 64-bit integers, expected 64-bit little-endian "
                "IEEE floats");
  EXPECT_EQ(message_of([&] { h5::read_string_attribute(g, "missing"); }),
            path + ": /group@missing: the attribute is missing");
  // A failure inside HDF5 carries the library's own innermost explanation.
  const std::string create = message_of([&] { f.root().create_group("new"); });
  EXPECT_EQ(create.rfind(path + ": /new: cannot create the group (HDF5: ", 0), 0u) << create;
}

TEST(H5Handle, HdfLibraryPrintsNothing) {
  ScratchDir dir("h5_silent");
  const std::string path = dir.file("garbage.h5");
  { std::ofstream(path) << "definitely not HDF5"; }
  const auto lock = h5::lock_library();
  testing::internal::CaptureStderr();
  EXPECT_THROW(h5::File::open_read_only(path), InputError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(H5Handle, HandleClosesOnceAndMoves) {
  const auto lock = h5::lock_library();
  h5::Handle a = h5::dataspace(H5Screate(H5S_SCALAR));
  const hid_t id = a.get();
  EXPECT_GT(H5Iis_valid(id), 0);
  h5::Handle b = std::move(a);
  EXPECT_FALSE(a.valid());
  EXPECT_EQ(b.get(), id);
  EXPECT_GE(b.close(), 0);
  EXPECT_LE(H5Iis_valid(id), 0);
  EXPECT_EQ(b.close(), 0);  // closing an empty handle is a no-op
}

}  // namespace
}  // namespace gs::io
