// HDF5 form of the stage records: bitwise round trips of every record type, and clear errors
// naming the object when a dataset or attribute is missing, misnamed, of the wrong length or of
// the wrong record type.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "io/hdf5/h5_handle.hpp"
#include "protocols/records_file.hpp"
#include "protocols/records_h5.hpp"
#include "record_fixtures.hpp"

namespace gs::protocols {
namespace {

namespace h5 = io::h5;

using namespace testing;

/// Writes `write(root)` to a records file and returns whatever `read(root)` gives back.
template <class Read>
auto round_trip(const std::string& path, const std::function<void(const h5::Group&)>& write,
                Read read) {
  write_records_file(path, "test", write);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  decltype(read(std::declval<const h5::Group&>())) out{};
  EXPECT_EQ(read_records_file(path, [&](const h5::Group& root) { out = read(root); }), "test");
  return out;
}

TEST(RecordsH5, StageReportRoundTripIsBitwise) {
  ScratchFile f("stage_report");
  for (StageEnd end : {StageEnd::completed, StageEnd::criterion, StageEnd::stopped}) {
    StageReport in = stage_report();
    in.end = end;
    const StageReport out = round_trip(
        f.path(), [&](const h5::Group& root) { write_record(root, "stage", in); },
        [](const h5::Group& root) { return read_stage_report(root, "stage"); });
    expect_equal(in, out);
  }
}

TEST(RecordsH5, SampleRecordRoundTripIsBitwise) {
  ScratchFile f("sample_record");
  const SampleRecord in = sample_record();
  const SampleRecord out = round_trip(
      f.path(), [&](const h5::Group& root) { write_record(root, "sample", in); },
      [](const h5::Group& root) { return read_sample_record(root, "sample"); });
  for (auto m : {&SampleRecord::height, &SampleRecord::packing_fraction,
                 &SampleRecord::coordination, &SampleRecord::coordination_without_rattlers,
                 &SampleRecord::mass, &SampleRecord::stress_bottom, &SampleRecord::stress_top,
                 &SampleRecord::kinetic_translational, &SampleRecord::kinetic_rotational,
                 &SampleRecord::elastic_energy})
    EXPECT_TRUE(same_bits(in.*m, out.*m));
  EXPECT_EQ(in.rattlers, out.rattlers);
  EXPECT_EQ(in.small_beads, out.small_beads);
  EXPECT_EQ(in.large_beads, out.large_beads);
  EXPECT_EQ(in.to_json().dump(), out.to_json().dump());
}

TEST(RecordsH5, PackingReportRoundTripIsBitwise) {
  ScratchFile f("packing_report");
  const dem::RandomPackingReport in{780, 220, 0.3 + kDenorm};
  const dem::RandomPackingReport out = round_trip(
      f.path(), [&](const h5::Group& root) { write_record(root, "packing", in); },
      [](const h5::Group& root) { return read_packing_report(root, "packing"); });
  EXPECT_EQ(in.small, out.small);
  EXPECT_EQ(in.large, out.large);
  EXPECT_TRUE(same_bits(in.packing_fraction, out.packing_fraction));
}

TEST(RecordsH5, CycleSeriesRoundTripIsBitwise) {
  ScratchFile f("cycle_series");
  const CycleSeries in = cycle_series();
  const CycleSeries out = round_trip(
      f.path(), [&](const h5::Group& root) { write_record(root, "shear", in); },
      [](const h5::Group& root) { return read_cycle_series(root, "shear"); });
  EXPECT_EQ(in.kind, out.kind);
  for (auto m : {&CycleSeries::lid_speed, &CycleSeries::leg_time, &CycleSeries::reference_height,
                 &CycleSeries::inertial_number, &CycleSeries::wave_speed_estimate})
    EXPECT_TRUE(same_bits(in.*m, out.*m));
  EXPECT_TRUE(same_bits(in.time, out.time));
  EXPECT_TRUE(same_bits(in.strain, out.strain));
  EXPECT_TRUE(same_bits(in.stress, out.stress));
  expect_equal(in.report, out.report);
}

TEST(RecordsH5, AcStepRecordRoundTripIsBitwise) {
  ScratchFile f("ac_step");
  for (auto [samples, slabs] :
       {std::pair<std::size_t, std::size_t>{5, 3}, {0, 0}, {4, 0}, {0, 2}}) {
    const AcStepRecord in = ac_step_record(samples, slabs);
    const AcStepRecord out = round_trip(
        f.path(), [&](const h5::Group& root) { write_record(root, "step", in); },
        [](const h5::Group& root) { return read_ac_step_record(root, "step"); });
    for (auto m : {&AcStepRecord::omega, &AcStepRecord::amplitude, &AcStepRecord::drive_strain,
                   &AcStepRecord::start_time, &AcStepRecord::mean_height, &AcStepRecord::layer_mass,
                   &AcStepRecord::sample_mass})
      EXPECT_TRUE(same_bits(in.*m, out.*m));
    EXPECT_TRUE(same_bits(in.wall_seconds, out.wall_seconds));
    EXPECT_EQ(in.periods, out.periods);
    EXPECT_EQ(in.averaging_periods, out.averaging_periods);
    EXPECT_EQ(in.samples_per_period, out.samples_per_period);
    EXPECT_EQ(in.layer_beads, out.layer_beads);
    for (auto m : {&AcStepRecord::time, &AcStepRecord::layer_height, &AcStepRecord::coordination,
                   &AcStepRecord::slipping_ratio, &AcStepRecord::layer_kinetic,
                   &AcStepRecord::total_kinetic, &AcStepRecord::bottom_y, &AcStepRecord::top_y,
                   &AcStepRecord::bottom_stress, &AcStepRecord::top_stress})
      EXPECT_TRUE(same_bits(in.*m, out.*m));
    ASSERT_EQ(in.slab_y.size(), out.slab_y.size()) << samples << " samples, " << slabs << " slabs";
    for (std::size_t s = 0; s < in.slab_y.size(); ++s)
      EXPECT_TRUE(same_bits(in.slab_y[s], out.slab_y[s]));
  }
}

TEST(RecordsH5, SeveralRecordsInOneFileWithChildren) {
  ScratchFile f("nested");
  write_records_file(f.path(), "protocol prepare", [&](const h5::Group& root) {
    const h5::Group stage = write_record(root, "compaction", stage_report());
    write_record(stage, "sample_after", sample_record());
    write_record(root, "compression", cycle_series());
  });
  read_records_file(f.path(), [&](const h5::Group& root) {
    expect_equal(read_stage_report(root, "compaction"), stage_report());
    EXPECT_EQ(read_sample_record(root.open_group("compaction"), "sample_after").rattlers, 113);
    EXPECT_EQ(read_cycle_series(root, "compression").kind, "shear");
  });
}

/// Writes a file with `write` (which may alter what it wrote through the raw HDF5 API before the
/// file is closed) and returns the message of `read`'s InputError ("" if it did not throw).
std::string read_error(const std::string& path, const std::function<void(const h5::Group&)>& write,
                       const std::function<void(const h5::Group&)>& read) {
  write_records_file(path, "test", write);
  try {
    read_records_file(path, read);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void rename_link(const h5::Group& g, const char* from, const char* to) {
  ASSERT_GE(H5Lmove(g.id(), from, g.id(), to, H5P_DEFAULT, H5P_DEFAULT), 0);
}

TEST(RecordsH5, MissingOrMisnamedDatasetNamesIt) {
  ScratchFile f("missing_dataset");
  const std::string misnamed = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "compression", cycle_series());
        rename_link(g, "stress_Pa", "stress_pa");
      },
      [](const h5::Group& root) { read_cycle_series(root, "compression"); });
  EXPECT_NE(misnamed.find("records.h5: /compression/stress_Pa: the dataset is missing"),
            std::string::npos)
      << misnamed;

  const std::string ac = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "step_0", ac_step_record());
        ASSERT_GE(H5Ldelete(g.id(), "slipping_ratio", H5P_DEFAULT), 0);
      },
      [](const h5::Group& root) { read_ac_step_record(root, "step_0"); });
  EXPECT_NE(ac.find("/step_0/slipping_ratio: the dataset is missing"), std::string::npos) << ac;

  const std::string slabs = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "step_0", ac_step_record());
        rename_link(g, "slab_y_m", "slab_y");
      },
      [](const h5::Group& root) { read_ac_step_record(root, "step_0"); });
  EXPECT_NE(slabs.find("/step_0/slab_y_m: the dataset is missing"), std::string::npos) << slabs;

  const std::string group = read_error(
      f.path(), [](const h5::Group& root) { write_record(root, "shear", cycle_series()); },
      [](const h5::Group& root) { read_cycle_series(root, "compression"); });
  EXPECT_NE(group.find("/compression: the group is missing"), std::string::npos) << group;
}

TEST(RecordsH5, MissingAttributeNamesIt) {
  ScratchFile f("missing_attribute");
  const std::string e = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "sample", sample_record());
        ASSERT_GE(H5Adelete(g.id(), "packing_fraction"), 0);
      },
      [](const h5::Group& root) { read_sample_record(root, "sample"); });
  EXPECT_NE(e.find("/sample@packing_fraction: the attribute is missing"), std::string::npos) << e;
}

TEST(RecordsH5, WrongLengthUnitsOrTypeAreErrors) {
  ScratchFile f("mismatch");
  // A series one value short: written under another record's sample count.
  const std::string length = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "compression", cycle_series());
        ASSERT_GE(H5Ldelete(g.id(), "strain", H5P_DEFAULT), 0);
        const std::vector<double> short_series = {1, 2, 3};
        h5::write_attribute(h5::write_array<double>(g, "strain", short_series), "units", "1");
      },
      [](const h5::Group& root) { read_cycle_series(root, "compression"); });
  EXPECT_NE(length.find("/compression/strain: has shape 3, expected 4"), std::string::npos)
      << length;

  const std::string units = read_error(
      f.path(),
      [](const h5::Group& root) {
        const h5::Group g = write_record(root, "compression", cycle_series());
        h5::write_attribute(g.open_dataset("stress_Pa"), "units", "kPa");
      },
      [](const h5::Group& root) { read_cycle_series(root, "compression"); });
  EXPECT_NE(units.find("/compression/stress_Pa@units: is \"kPa\", expected \"Pa\""),
            std::string::npos)
      << units;

  const std::string type = read_error(
      f.path(), [](const h5::Group& root) { write_record(root, "sample", stage_report()); },
      [](const h5::Group& root) { read_sample_record(root, "sample"); });
  EXPECT_NE(type.find("/sample: holds a record of type \"stage_report\", expected "
                      "\"sample_record\""),
            std::string::npos)
      << type;
}

TEST(RecordsH5, UnequalSeriesAreRefusedOnWrite) {
  ScratchFile f("unequal");
  CycleSeries c = cycle_series();
  c.stress.pop_back();
  EXPECT_THROW(write_records_file(f.path(), "test",
                                  [&](const h5::Group& root) { write_record(root, "c", c); }),
               InputError);
  AcStepRecord a = ac_step_record();
  a.slab_y[1].pop_back();
  EXPECT_THROW(write_records_file(f.path(), "test",
                                  [&](const h5::Group& root) { write_record(root, "a", a); }),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(f.path()));
  EXPECT_FALSE(std::filesystem::exists(f.path() + ".tmp"));
}

TEST(RecordsFile, HeaderIsChecked) {
  ScratchFile f("header");
  {
    const auto lock = h5::lock_library();
    h5::File file = h5::File::create(f.path(), h5::Format::checksummed);
    h5::write_attribute(file.root(), "format", "grainsweep-checkpoint");
    file.close();
  }
  try {
    read_records_file(f.path(), [](const h5::Group&) {});
    FAIL() << "a checkpoint was read as a records file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a grainsweep records file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_records_file(f.path() + ".absent", [](const h5::Group&) {}), InputError);
}

TEST(RecordsFile, FailedWriteLeavesThePreviousFile) {
  ScratchFile f("atomic");
  write_records_file(f.path(), "first",
                     [](const h5::Group& root) { write_record(root, "s", sample_record()); });
  EXPECT_THROW(write_records_file(f.path(), "second",
                                  [](const h5::Group&) { throw InputError("interrupted"); }),
               InputError);
  EXPECT_EQ(read_records_file(f.path(), [](const h5::Group&) {}), "first");
  EXPECT_FALSE(std::filesystem::exists(f.path() + ".tmp"));
}

}  // namespace
}  // namespace gs::protocols
