// Named-column tables: exact round trip in column order with units, and refusal of tables that
// cannot be stored faithfully.

#include "io/hdf5/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using test::same_bytes;
using test::ScratchDir;

TEST(Table, FileRoundTripKeepsOrderUnitsAndBits) {
  ScratchDir dir("table_round_trip");
  const std::string path = dir.file("moduli.h5");
  // Names deliberately out of alphabetical order: HDF5 would list them sorted.
  const std::vector<std::string> names = {"pressure", "bulk_modulus", "amplitude"};
  const std::vector<std::string> units = {"Pa", "Pa", "m"};
  const std::vector<std::vector<double>> columns = {
      {1e5, 2e5, 7e5},
      {std::nan(""), -0.0, 1.0 / 3.0},
      {std::numeric_limits<double>::denorm_min(), 1e-9, -1e300}};
  write_table_file(path, "results", names, columns, units);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const ColumnTable t = read_table_file(path, "results");
  EXPECT_EQ(t.names, names);
  EXPECT_EQ(t.units, units);
  ASSERT_EQ(t.columns.size(), columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k)
    EXPECT_TRUE(same_bytes(t.columns[k], columns[k])) << names[k];
}

TEST(Table, SeveralTablesInOneFileAndNoUnits) {
  ScratchDir dir("table_group");
  const std::string path = dir.file("analysis.h5");
  {
    const auto lock = h5::lock_library();
    h5::File f = h5::File::create(path, h5::Format::checksummed);
    const h5::Group analysis = f.root().create_group("analysis");
    write_table(analysis, "spectrum", {"frequency_Hz", "amplitude_m"}, {{1, 2, 3}, {4, 5, 6}});
    write_table(analysis, "empty", {"x"}, {{}}, {"s"});
    write_table(analysis, "no_columns", {}, {});
    f.close();
  }
  const auto lock = h5::lock_library();
  h5::File f = h5::File::open_read_only(path);
  const h5::Group analysis = f.root().open_group("analysis");
  const ColumnTable spectrum = read_table(analysis, "spectrum");
  EXPECT_EQ(spectrum.names, (std::vector<std::string>{"frequency_Hz", "amplitude_m"}));
  EXPECT_EQ(spectrum.units, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(spectrum.columns[1], (std::vector<double>{4, 5, 6}));
  const ColumnTable empty = read_table(analysis, "empty");
  ASSERT_EQ(empty.columns.size(), 1u);
  EXPECT_TRUE(empty.columns[0].empty());
  EXPECT_EQ(empty.units[0], "s");
  EXPECT_TRUE(read_table(analysis, "no_columns").names.empty());
}

TEST(Table, RefusesTablesItCannotStore) {
  ScratchDir dir("table_refused");
  const std::string path = dir.file("bad.h5");
  auto message_of = [&](const std::vector<std::string>& names,
                        const std::vector<std::vector<double>>& columns,
                        const std::vector<std::string>& units) -> std::string {
    try {
      write_table_file(path, "t", names, columns, units);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(message_of({"a", "b"}, {{1, 2}, {3}}, {}),
            path + ": /t: column \"b\" has 1 rows, column \"a\" has 2");
  EXPECT_EQ(message_of({"a", "a"}, {{1}, {2}}, {}), path + ": /t: column name \"a\" appears twice");
  EXPECT_NE(message_of({"a/b"}, {{1}}, {}).find("without '/'"), std::string::npos);
  EXPECT_NE(message_of({""}, {{1}}, {}).find("non-empty"), std::string::npos);
  EXPECT_EQ(message_of({"a"}, {{1}, {2}}, {}), path + ": /t: 1 column names for 2 columns");
  EXPECT_EQ(message_of({"a", "b"}, {{1}, {2}}, {"Pa"}),
            path + ": /t: 1 units for 2 columns; give one per column or none");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Table, MissingTableNamesFileAndGroup) {
  ScratchDir dir("table_missing");
  const std::string path = dir.file("t.h5");
  write_table_file(path, "present", {"x"}, {{1}});
  try {
    read_table_file(path, "absent");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": /absent: the group is missing");
  }
}

}  // namespace
}  // namespace gs::io
