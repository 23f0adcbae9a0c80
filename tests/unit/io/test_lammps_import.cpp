// `grainsweep import` (io/lammps_import.hpp): export -> import -> export gives the same data file,
// a scene survives export and import, dumps override the data file and give the histories with
// LIGGGHTS' sign, and every bad file names the file, the line and what was expected.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_import.hpp"
#include "io/scene_json.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using test::ScratchDir;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A generated packing with velocities and spins (ids 0..n-1).
dem::DemState packing() {
  Scene scene = parse_scene(Json::parse(R"({
    "box": {"lx": 3.5e-3, "lz": 3.5e-3},
    "walls": {"bottom": {"y": 0.0}, "top": {"y": 1.2e-2}},
    "generator": {"type": "random", "count": 120, "seed": 4}, "steps": 0})"));
  dem::DemState& s = scene.state;
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    s.particles.velocity[k] = Vec3(1e-3 * double(k), -2e-3, 0.5e-3);
    s.particles.angular_velocity[k] = Vec3(0.1, 0.2 * double(k), -3.0);
  }
  return s;
}

TEST(LammpsImport, ExportImportExportGivesTheSameFile) {
  ScratchDir dir("lammps_round_trip");
  const dem::DemState s = packing();
  write_lammps_data(dir.file("a.data"), s);
  LammpsImport in;
  in.data_file = dir.file("a.data");
  const ImportedScene imported = import_lammps(in);
  EXPECT_EQ(imported.beads, s.particles.size());
  const Scene back = parse_scene(imported.scene);
  write_lammps_data(dir.file("b.data"), back.state);
  EXPECT_EQ(read_text(dir.file("a.data")), read_text(dir.file("b.data")));
  // The state itself comes back: ids, radii, positions, velocities, spins, box and walls.
  const dem::Particles &p = s.particles, &q = back.state.particles;
  EXPECT_EQ(p.id, q.id);
  EXPECT_EQ(p.radius, q.radius);
  EXPECT_EQ(p.mass, q.mass);
  EXPECT_EQ(p.position, q.position);
  EXPECT_EQ(p.velocity, q.velocity);
  EXPECT_EQ(p.angular_velocity, q.angular_velocity);
  EXPECT_EQ(back.state.box.lx(), s.box.lx());
  EXPECT_EQ(back.state.walls[1].y, s.walls[1].y);
}

/// Three beads as LIGGGHTS would write them: atoms 1 and 2 touching, atom 3 on the floor.
struct Files {
  ScratchDir dir{"lammps_import"};
  std::string data = dir.file("s.data"), atoms = dir.file("a.dump"), pairs = dir.file("p.dump"),
              walls = dir.file("w.dump");
  Files() {
    write_text(data, R"(LAMMPS data file via write_data

3 atoms
1 atom types

0 4e-3 xlo xhi
-1e-4 4e-3 ylo yhi
0 4e-3 zlo zhi

Atoms # granular

1 1 6e-4 2500 1e-3 2e-3 1e-3 0 0 0
2 1 6e-4 2500 1.598e-3 2e-3 1e-3 0 0 0
3 1 6e-4 2500 3e-3 2.99e-4 3e-3 0 0 0

Velocities

1 0 0 0 0 0 0
2 0 0 0 0 0 0
3 0 0 0 0 0 0
)");
    write_text(atoms, dump("ATOMS", 3, "id type radius x y z vx vy vz omegax omegay omegaz",
                           "1 1 3e-4 1e-3 2e-3 1e-3 0.01 0 0 0 0 5\n"
                           "2 1 3e-4 1.598e-3 2e-3 1e-3 0 0 0 0 0 0\n"
                           "3 1 3e-4 3e-3 2.99e-4 3e-3 0 0 0 1 0 0\n"));
    // compute pair/gran/local id force history: id1 id2 periodic, fx fy fz, shear x y z.
    write_text(pairs, dump("ENTRIES", 1, local_columns("c_p", 9), "2 1 0 1 0 0 0 -1e-9 2e-9\n"));
    // compute wall/gran/local id vel history: v_wall, v_atom, mesh tri atom, shear x y z (the
    // compute's column order is fixed: vel before id).
    write_text(walls, dump("ENTRIES", 1, local_columns("c_w", 12),
                           "0.5 -0.25 0 0 0 0 0 1 3 3e-9 0 1e-9\n"));
  }
  /// A one-snapshot dump at step 500 (`items`: ATOMS for dump custom, ENTRIES for dump local).
  static std::string dump(const std::string& items, int rows, const std::string& columns,
                          const std::string& body) {
    return "ITEM: TIMESTEP\n500\nITEM: NUMBER OF " + items + "\n" + std::to_string(rows) +
           "\nITEM: BOX BOUNDS pp ff pp\n0 4e-3\n-1e-4 4e-3\n0 4e-3\nITEM: " + items + " " +
           columns + "\n" + body;
  }
  static std::string local_columns(const std::string& compute, int count) {
    std::string out;
    for (int c = 1; c <= count; ++c)
      out += (c > 1 ? " " : "") + compute + "[" + std::to_string(c) + "]";
    return out;
  }
  LammpsImport options() const {
    LammpsImport in;
    in.data_file = data;
    in.atom_dump = atoms;
    in.pair_dump = pairs;
    in.pair_fields = {"id", "force", "history"};
    in.wall_dump = walls;
    in.wall_fields = {"id", "vel", "history"};
    in.bottom_y = 0.0;
    in.base = Json::parse(R"({"material": {"friction": 0.3}, "steps": 7})");
    return in;
  }
};

TEST(LammpsImport, DumpsGiveStateHistoriesAndWallVelocity) {
  const Files f;
  const ImportedScene imported = import_lammps(f.options());
  EXPECT_EQ(imported.timestep, 500);
  EXPECT_EQ(imported.pair_histories, 1u);
  EXPECT_EQ(imported.wall_histories, 1u);
  const Json& doc = imported.scene;
  EXPECT_EQ(doc["steps"], 7);
  EXPECT_EQ(doc["material"]["friction"], 0.3);
  EXPECT_EQ(doc["material"]["density"], 2500.0);
  EXPECT_EQ(doc["walls"]["bottom"]["y"], 0.0);
  EXPECT_EQ(doc["walls"]["top"]["y"], 4e-3);
  EXPECT_EQ(doc["walls"]["bottom"]["velocity_y"], -0.25);
  EXPECT_EQ(doc["walls"]["bottom"]["velocity_x"], 0.5);
  // Atom id = grainsweep id + 1; the history keeps LIGGGHTS' orientation (i = id1).
  const Json& h = doc["tangential_history"];
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0]["i"], 1);
  EXPECT_EQ(h[0]["j"], 0);
  EXPECT_EQ(h[0]["xi"], Json::parse("[0, -1e-9, 2e-9]"));
  EXPECT_EQ(h[1]["i"], 2);
  EXPECT_EQ(h[1]["wall"], "bottom");
  const Scene scene = parse_scene(doc);
  const dem::DemState& s = scene.state;
  EXPECT_EQ(s.particles.id[0], 0);
  EXPECT_EQ(s.particles.velocity[0], Vec3(0.01, 0, 0));
  EXPECT_EQ(s.particles.angular_velocity[0], Vec3(0, 0, 5));
  // Stored as slot pair (0, 1): the history of bead 0 relative to bead 1 is the negative.
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.pairs.tangential_displacement[0], Vec3(0, 1e-9, -2e-9));
  EXPECT_EQ(s.wall_contacts.tangential_displacement[0][2], Vec3(3e-9, 0, 1e-9));
}

std::string error_of(const LammpsImport& in) {
  try {
    (void)import_lammps(in);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const LammpsImport& in, const std::string& where, const std::string& detail) {
  const std::string e = error_of(in);
  EXPECT_NE(e.find(where), std::string::npos) << "expected '" << where << "' in '" << e << "'";
  EXPECT_NE(e.find(detail), std::string::npos) << "expected '" << detail << "' in '" << e << "'";
}

/// `text` with the first occurrence of `from` replaced.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(LammpsImport, BadDataFilesNameFileAndLine) {
  Files f;
  const std::string good = read_text(f.data);
  LammpsImport in = f.options();
  const auto with_data = [&](const std::string& text) {
    write_text(f.data, text);
    return in;
  };
  in.data_file = f.dir.file("missing.data");
  expect_error(in, "missing.data", "cannot open");
  in.data_file = f.data;
  expect_error(with_data(replaced(good, "3 atoms", "4 atoms")),
               "s.data:1:", "4, the count in the header");
  expect_error(
      with_data(replaced(good, "3 1 6e-4 2500 3e-3 2.99e-4 3e-3 0 0 0", "3 1 6e-4 2500 3e-3")),
      "s.data:14:", "7 or 10");
  expect_error(with_data(replaced(good, "2 1 6e-4", "1 1 6e-4")), "s.data:13:", "unique atom ids");
  expect_error(with_data(replaced(good, "Atoms # granular", "Atoms # bond")),
               "s.data:10:", "granular or sphere");
  expect_error(with_data(replaced(good, "3 1 6e-4 2500", "3 2 6e-4 2500")),
               "s.data:14:", "one atom type");
  expect_error(with_data(replaced(good, "3 1 6e-4 2500", "3 1 6e-4 2600")),
               "s.data:14:", "one density");
  expect_error(with_data(replaced(good, "2 1 6e-4 2500", "2 1 -6e-4 2500")),
               "s.data:13:", "positive diameter");
  expect_error(with_data(replaced(good, "1 1 6e-4 2500 1e-3", "1 1 6e-4 2500 abc")),
               "s.data:12:", "finite number");
  expect_error(with_data(replaced(good, "1 1 6e-4 2500", "0 1 6e-4 2500")),
               "s.data:12:", "at least 1");
  expect_error(with_data(replaced(good, "0 4e-3 zlo zhi", "")), "s.data:1:", "box bounds");
  expect_error(with_data(replaced(good, "3 0 0 0 0 0 0", "9 0 0 0 0 0 0")),
               "s.data:20:", "an atom of the Atoms section");
}

TEST(LammpsImport, BadDumpsAndOptionsNameTheirSource) {
  Files f;
  const std::string atoms = read_text(f.atoms), pairs = read_text(f.pairs),
                    walls = read_text(f.walls);
  LammpsImport in = f.options();
  write_text(f.atoms, replaced(atoms, "3 1 3e-4 3e-3", "7 1 3e-4 3e-3"));
  expect_error(in, "a.dump:12:", "an atom id of the data file");
  write_text(f.atoms, replaced(replaced(atoms, "3 1 3e-4 3e-3 2.99e-4 3e-3 0 0 0 1 0 0\n", ""),
                               "ITEM: NUMBER OF ATOMS\n3", "ITEM: NUMBER OF ATOMS\n2"));
  expect_error(in, "s.data:14:", "every atom of the data file in the atom dump");
  write_text(f.atoms, replaced(atoms, "ITEM: ATOMS id", "ITEM: ATOMS ident"));
  expect_error(in, "a.dump", "no column \"id\"");
  write_text(f.atoms, replaced(atoms, "500", "400"));
  expect_error(in, "p.dump", "the other dumps' at 400");
  write_text(f.atoms, atoms);
  in.timestep = 10;
  expect_error(in, "a.dump", "no snapshot at timestep 10");
  in.timestep.reset();

  write_text(f.pairs, replaced(pairs, "2 1 0 1 0 0", "2 3 0 1 0 0"));
  expect_error(in, "p.dump:10:", "touching atoms");
  write_text(f.pairs, replaced(pairs, "0 -1e-9 2e-9", "0 -1e-9"));
  expect_error(in, "p.dump:10:", "one per column");
  write_text(f.pairs, pairs);
  in.pair_fields = {"id", "force", "history", "delta"};
  expect_error(in, "p.dump", "plus at least 3 of the history");
  in.pair_fields = {"id", "forces", "history"};
  expect_error(in, "--pair-fields", "\"forces\"");
  in.pair_fields = {"force", "history"};
  expect_error(in, "--pair-fields", "need \"id\" and \"history\"");
  in = f.options();

  write_text(f.walls, replaced(walls, "0.5 -0.25 0 0", "0.5 -0.25 0.1 0"));
  expect_error(in, "w.dump:10:", "walls moving in x and y only");
  write_text(f.walls, replaced(walls, "0 1 3 3e-9", "0 1 1 3e-9"));
  expect_error(in, "w.dump:10:", "touching one wall");
  write_text(f.walls, walls);
  in.wall_meshes = {"top"};
  expect_error(in, "w.dump:10:", "touching its wall");
  in.wall_meshes = {"side"};
  expect_error(in, "--wall-meshes", "bottom or top");
  in = f.options();
  in.top_y = -1.0;
  expect_error(in, "--top", "above the bottom wall");
}

}  // namespace
}  // namespace gs::io
