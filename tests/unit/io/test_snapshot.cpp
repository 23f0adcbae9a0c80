// Snapshots: the H5MD groups, attributes and values, read back with the bare C API (not with
// the writer's helpers), and the XDMF sidecar that points ParaView at them.

#include "io/hdf5/snapshot.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <iterator>

#include "io/hdf5/h5_handle.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using namespace gs::dem;
using test::ScratchDir;

const DemState& stepped() {
  static const DemState state = [] {
    DemState s = test::make_packing();
    Stepper(s, 1).run(12000);
    return s;
  }();
  return state;
}

std::vector<hsize_t> dims_of(hid_t file, const char* path) {
  const hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t space = H5Dget_space(d);
  std::vector<hsize_t> dims(std::size_t(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(d);
  return dims;
}

template <class T>
std::vector<T> read_all(hid_t file, const char* path, hid_t memory_type, std::size_t count) {
  std::vector<T> out(count);
  const hid_t d = H5Dopen2(file, path, H5P_DEFAULT);
  EXPECT_GE(H5Dread(d, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << path;
  H5Dclose(d);
  return out;
}

std::string string_attribute(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return "(missing)";
  const hid_t type = H5Aget_type(a);
  std::string value(H5Tget_size(type), '\0');
  H5Aread(a, type, value.data());
  H5Tclose(type);
  H5Aclose(a);
  return value.substr(0, value.find('\0'));
}

class Snapshot : public testing::Test {
 protected:
  void SetUp() override {
    write_snapshot(path_, stepped(), SnapshotInfo{"Test Author"});
    lock_ = h5::lock_library();
    file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
  }
  // One directory per test: ctest runs the cases of this fixture in parallel processes.
  ScratchDir dir_{std::string("snapshot_") +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  std::string path_ = dir_.file("frame.h5");
  std::unique_lock<std::recursive_mutex> lock_;
  hid_t file_ = -1;
};

TEST_F(Snapshot, HasH5mdMetadata) {
  std::int64_t version[2] = {0, 0};
  const hid_t a = H5Aopen_by_name(file_, "/h5md", "version", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  H5Aread(a, H5T_NATIVE_INT64, version);
  H5Aclose(a);
  EXPECT_EQ(version[0], 1);
  EXPECT_EQ(version[1], 1);
  EXPECT_EQ(string_attribute(file_, "/h5md/author", "name"), "Test Author");
  EXPECT_EQ(string_attribute(file_, "/h5md/creator", "name"), "grainsweep");
  EXPECT_NE(string_attribute(file_, "/h5md/creator", "version"), "(missing)");
}

TEST_F(Snapshot, BoxDescribesPeriodicXzAndWalls) {
  const DemState& s = stepped();
  std::int64_t dimension = 0;
  const hid_t a =
      H5Aopen_by_name(file_, "/particles/all/box", "dimension", H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT64, &dimension);
  H5Aclose(a);
  EXPECT_EQ(dimension, 3);
  const hid_t b =
      H5Aopen_by_name(file_, "/particles/all/box", "boundary", H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Aget_type(b);
  const std::size_t width = H5Tget_size(type);
  std::vector<char> raw(3 * width);
  H5Aread(b, type, raw.data());
  H5Tclose(type);
  H5Aclose(b);
  EXPECT_STREQ(raw.data(), "periodic");
  EXPECT_STREQ(raw.data() + width, "none");
  EXPECT_STREQ(raw.data() + 2 * width, "periodic");
  const auto edges = read_all<double>(file_, "/particles/all/box/edges", H5T_NATIVE_DOUBLE, 3);
  EXPECT_EQ(edges[0], 3.5e-3);
  EXPECT_EQ(edges[1], s.walls[1].y - s.walls[0].y);
  EXPECT_EQ(edges[2], 3.5e-3);
}

TEST_F(Snapshot, ParticleElementsHoldOneFrame) {
  const DemState& s = stepped();
  const std::size_t n = s.particles.size();
  EXPECT_EQ(dims_of(file_, "/particles/all/position/value"), (std::vector<hsize_t>{1, n, 3}));
  EXPECT_EQ(dims_of(file_, "/particles/all/velocity/value"), (std::vector<hsize_t>{1, n, 3}));
  EXPECT_EQ(dims_of(file_, "/particles/all/image/value"), (std::vector<hsize_t>{1, n, 3}));
  EXPECT_EQ(dims_of(file_, "/particles/all/radius/value"), (std::vector<hsize_t>{1, n}));
  EXPECT_EQ(dims_of(file_, "/particles/all/id/value"), (std::vector<hsize_t>{1, n}));
  for (const char* element : {"position", "velocity", "radius", "id", "image"}) {
    const std::string base = std::string("/particles/all/") + element;
    EXPECT_EQ(dims_of(file_, (base + "/step").c_str()), std::vector<hsize_t>{1}) << element;
    EXPECT_EQ(dims_of(file_, (base + "/time").c_str()), std::vector<hsize_t>{1}) << element;
  }
  const auto x = read_all<double>(file_, "/particles/all/position/value", H5T_NATIVE_DOUBLE, 3 * n);
  for (std::size_t k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(x[3 * k + c], s.particles.position[k][c]) << k;
  const auto r = read_all<double>(file_, "/particles/all/radius/value", H5T_NATIVE_DOUBLE, n);
  EXPECT_EQ(r, s.particles.radius);
  const auto id = read_all<std::int64_t>(file_, "/particles/all/id/value", H5T_NATIVE_INT64, n);
  EXPECT_EQ(id, s.particles.id);
  const auto step =
      read_all<std::int64_t>(file_, "/particles/all/position/step", H5T_NATIVE_INT64, 1);
  EXPECT_EQ(step[0], s.step);
  const auto time = read_all<double>(file_, "/particles/all/position/time", H5T_NATIVE_DOUBLE, 1);
  EXPECT_EQ(time[0], s.time);
  EXPECT_EQ(string_attribute(file_, "/particles/all/velocity/value", "unit"), "m s-1");
}

TEST_F(Snapshot, ObservablesHoldWallPositionsAndStresses) {
  const DemState& s = stepped();
  // Compressive positive: the beads push the top wall up (+y) and the bottom wall down.
  const double area = s.box.lx() * s.box.lz();
  const double top_stress = s.walls[1].force.y() / area;
  const double bottom_stress = -s.walls[0].force.y() / area;
  ASSERT_GT(top_stress, 0);
  auto value = [&](const char* name) {
    return read_all<double>(file_, (std::string("/observables/") + name + "/value").c_str(),
                            H5T_NATIVE_DOUBLE, 1)[0];
  };
  EXPECT_EQ(value("wall_top_y"), s.walls[1].y);
  EXPECT_EQ(value("wall_bottom_y"), s.walls[0].y);
  EXPECT_EQ(value("wall_bottom_x"), s.walls[0].x);
  EXPECT_DOUBLE_EQ(value("wall_top_normal_stress"), top_stress);
  EXPECT_DOUBLE_EQ(value("wall_bottom_normal_stress"), bottom_stress);
  EXPECT_DOUBLE_EQ(value("wall_top_shear_stress"), s.walls[1].force.x() / area);
  EXPECT_EQ(string_attribute(file_, "/observables/wall_top_normal_stress/value", "unit"), "Pa");
}

TEST_F(Snapshot, XdmfSidecarNamesTheDatasets) {
  const std::string xdmf = dir_.file("frame.xdmf");
  ASSERT_EQ(xdmf_path(path_), xdmf);
  std::ifstream in(xdmf);
  ASSERT_TRUE(in) << xdmf;
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string n = std::to_string(stepped().particles.size());
  EXPECT_NE(text.find("<Xdmf Version=\"2.0\">"), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\""),
            std::string::npos);
  EXPECT_NE(text.find("<Geometry GeometryType=\"XYZ\">"), std::string::npos);
  EXPECT_NE(text.find("frame.h5:/particles/all/position/value"), std::string::npos);
  EXPECT_NE(text.find("frame.h5:/particles/all/velocity/value"), std::string::npos);
  EXPECT_NE(text.find("frame.h5:/particles/all/radius/value"), std::string::npos);
  EXPECT_NE(text.find("<Attribute Name=\"radius\" AttributeType=\"Scalar\""), std::string::npos);
  EXPECT_NE(text.find("<Attribute Name=\"velocity\" AttributeType=\"Vector\""), std::string::npos);
  // The hyperslab picks frame 0 of the 1 x N x 3 dataset.
  EXPECT_NE(text.find("0 0 0  1 1 1  1 " + n + " 3"), std::string::npos);
  EXPECT_EQ(text.rfind("</Xdmf>\n"), text.size() - 8);
  EXPECT_FALSE(std::filesystem::exists(path_ + ".tmp"));
  EXPECT_FALSE(std::filesystem::exists(xdmf + ".tmp"));
}

TEST(SnapshotPath, XdmfNameReplacesH5Suffix) {
  EXPECT_EQ(xdmf_path("out/frame_0001.h5"), "out/frame_0001.xdmf");
  EXPECT_EQ(xdmf_path("out/frame.hdf5"), "out/frame.hdf5.xdmf");
  EXPECT_EQ(xdmf_path(".h5"), ".h5.xdmf");
}

}  // namespace
}  // namespace gs::io
