// A state made by LIGGGHTS 3.8 (tests/data/liggghts_packing, README.md there): 300 beads
// between a fixed bottom wall and a servo top wall at 8 N, with the shear histories of 624
// bead-bead and 49 bead-wall contacts. Imported with `grainsweep import` (io/lammps_import.hpp),
//  * one force evaluation reproduces LIGGGHTS' per-contact forces and torques (its
//    compute pair/gran/local and wall/gran/local, which re-evaluate the dumped state without
//    advancing the history) to 1e-6 relative, and its wall forces;
//  * the servo continuation follows LIGGGHTS' for 5000 steps in the top wall's position and in
//    both wall forces, to a tolerance set from the measured spread of rounding-level
//    perturbations of grainsweep's own run (README.md there).
// The committed dumps are all it needs (no LIGGGHTS).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "dem/observe/contact_report.hpp"
#include "dem/stepper.hpp"
#include "io/lammps_import.hpp"
#include "io/scene_json.hpp"
#include "support/report.hpp"

namespace gs::validation {
namespace {

const std::string kDir = std::string(GS_SOURCE_DIR) + "/tests/data/liggghts_packing/";

/// The number rows of a dump local file (after "ITEM: ENTRIES").
std::vector<std::vector<double>> local_rows(const std::string& file) {
  std::ifstream in(kDir + file);
  EXPECT_TRUE(in) << file;
  std::vector<std::vector<double>> rows;
  bool entries = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ITEM: ENTRIES", 0) == 0) {
      entries = true;
      continue;
    }
    if (!entries) continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (double x; words >> x;) row.push_back(x);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

/// continuation.txt: step, ke, top y, top force (3), bottom force (3); the first row is the state.
std::vector<std::vector<double>> continuation() {
  std::ifstream in(kDir + "continuation.txt");
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (double x; words >> x;) row.push_back(x);
    rows.push_back(row);
  }
  return rows;
}

io::Scene imported_state() {
  io::LammpsImport in;
  in.data_file = kDir + "state.data";
  in.atom_dump = kDir + "state_atoms.dump";
  in.pair_dump = kDir + "state_pairs.dump";
  in.pair_fields = {"id", "force", "torque", "history"};
  in.wall_dump = kDir + "state_walls.dump";
  in.wall_fields = {"id", "vel", "force", "torque", "history"};
  in.wall_meshes = {"bottom", "top"};
  in.bottom_y = 0.0;
  in.top_y = continuation().at(0).at(2);
  in.base = io::read_json_file(kDir + "base_scene.json");
  return io::parse_scene(io::import_lammps(in).scene);
}

double relative(const Vec3& a, const Vec3& b) {
  return (a - b).norm() / b.norm();
}

TEST(LiggghtsState, OneEvaluationReproducesItsContactForces) {
  io::Scene scene = imported_state();
  dem::DemState& s = scene.state;
  dem::Stepper stepper(s, 1);
  stepper.set_record_contacts(true);
  stepper.evaluate_forces();
  // grainsweep's contacts by (id of the first bead, id of the partner; -1 - side for a wall).
  std::map<std::pair<std::int64_t, std::int64_t>, dem::ContactReportRow> gs;
  for (const dem::ContactReportRow& c :
       dem::contact_report(s, stepper.candidates(), stepper.contact_record()))
    gs[{s.particles.id[c.i], c.wall < 0 ? s.particles.id[c.j] : -1 - c.wall}] = c;

  // Pair rows: id1 id2 periodic | force on id1 | torque on id1 | shear history.
  double worst_force = 0, worst_torque = 0;
  std::size_t matched = 0;
  for (const std::vector<double>& r : local_rows("state_pairs.dump")) {
    const std::int64_t a = std::int64_t(r[0]) - 1, b = std::int64_t(r[1]) - 1;
    const Vec3 f(r[3], r[4], r[5]), t(r[6], r[7], r[8]);
    if (f == Vec3::Zero()) continue;  // listed but not touching
    const bool forward = gs.count({a, b}) > 0;
    const auto it = gs.find(forward ? std::make_pair(a, b) : std::make_pair(b, a));
    ASSERT_NE(it, gs.end()) << "LIGGGHTS contact " << a << "-" << b << " missing";
    const dem::ContactReportRow& c = it->second;
    const Vec3 force = c.normal_force + c.tangential_force;
    const Vec3 gs_force = forward ? force : Vec3(-force);
    const Vec3 gs_torque = forward ? c.torque_i : c.torque_j;
    worst_force = std::max(worst_force, relative(gs_force, f));
    worst_torque = std::max(worst_torque, relative(gs_torque, t));
    gs.erase(it);
    ++matched;
  }
  // Wall rows: v_wall | v_atom | mesh tri atom | force | torque | shear history.
  Vec3 wall_force[2] = {Vec3::Zero(), Vec3::Zero()},
       lg_wall_force[2] = {Vec3::Zero(), Vec3::Zero()};
  for (const std::vector<double>& r : local_rows("state_walls.dump")) {
    const int side = int(r[6]);
    const std::int64_t a = std::int64_t(r[8]) - 1;
    const Vec3 f(r[9], r[10], r[11]), t(r[12], r[13], r[14]);
    if (f == Vec3::Zero()) continue;  // a near row of contact_distance_factor, not touching
    const auto it = gs.find({a, -1 - side});
    ASSERT_NE(it, gs.end()) << "LIGGGHTS wall contact of " << a << " missing";
    const Vec3 force = it->second.normal_force + it->second.tangential_force;
    worst_force = std::max(worst_force, relative(force, f));
    worst_torque = std::max(worst_torque, relative(it->second.torque_i, t));
    wall_force[side] -= force;  // the force on the wall
    lg_wall_force[side] -= f;
    gs.erase(it);
    ++matched;
  }
  EXPECT_TRUE(gs.empty()) << gs.size() << " grainsweep contacts LIGGGHTS does not have";
  report("liggghts_state_contacts", double(matched));
  report("liggghts_state_worst_contact_force_rel", worst_force);
  report("liggghts_state_worst_contact_torque_rel", worst_torque);
  EXPECT_EQ(matched, 624u + 49u);
  EXPECT_LT(worst_force, 1e-6);
  EXPECT_LT(worst_torque, 1e-6);
  for (int side = 0; side < 2; ++side) {
    const double rel = relative(s.walls[side].force, lg_wall_force[side]);
    report(side ? "liggghts_state_top_wall_force_rel" : "liggghts_state_bottom_wall_force_rel",
           rel);
    EXPECT_LT(rel, 1e-9);
    EXPECT_LT(relative(s.walls[side].force, wall_force[side]), 1e-14);  // the report's split
  }
}

/// Every 100 steps for 5000 steps: top wall y, top force, bottom force.
struct Sample {
  double y;
  Vec3 top, bottom;
};

std::vector<Sample> run_continuation(io::Scene scene) {
  dem::DemState& s = scene.state;
  dem::Stepper stepper(s, 1);
  std::vector<Sample> out;
  for (int chunk = 0; chunk < 50; ++chunk) {
    stepper.run(100);
    out.push_back({s.walls[1].y, s.walls[1].force, s.walls[0].force});
  }
  return out;
}

TEST(LiggghtsState, ContinuationFollowsLiggghtsToRoundingGrowth) {
  const std::vector<std::vector<double>> lg = continuation();
  ASSERT_EQ(lg.size(), 51u);
  const io::Scene scene = imported_state();
  const std::vector<Sample> gs = run_continuation(scene);
  // The same start with every bead moved by one ulp in x: how far rounding alone carries the
  // trajectory in 5000 steps.
  io::Scene nudged = scene;
  for (Vec3& x : nudged.state.particles.position) x.x() = std::nextafter(x.x(), 1.0);
  const std::vector<Sample> ulp = run_continuation(nudged);
  const double y0 = lg[0][2];
  double travel = 0, dy_lg = 0, dy_ulp = 0, df_lg = 0, df_ulp = 0;
  for (std::size_t k = 0; k < gs.size(); ++k) {
    const std::vector<double>& r = lg[k + 1];
    const Vec3 top(r[3], r[4], r[5]), bottom(r[6], r[7], r[8]);
    travel = std::max(travel, std::abs(r[2] - y0));
    dy_lg = std::max(dy_lg, std::abs(gs[k].y - r[2]));
    dy_ulp = std::max(dy_ulp, std::abs(gs[k].y - ulp[k].y));
    df_lg = std::max({df_lg, relative(gs[k].top, top), relative(gs[k].bottom, bottom)});
    df_ulp =
        std::max({df_ulp, relative(gs[k].top, ulp[k].top), relative(gs[k].bottom, ulp[k].bottom)});
  }
  report("liggghts_continuation_top_travel_m", travel);
  report("liggghts_continuation_top_y_diff_m", dy_lg);
  report("liggghts_continuation_top_y_diff_one_ulp_m", dy_ulp);
  report("liggghts_continuation_wall_force_rel", df_lg);
  report("liggghts_continuation_wall_force_rel_one_ulp", df_ulp);
  // Rounding alone, measured (README.md there): ten perturbations of grainsweep's start by one
  // ulp (positions, velocities, dt, top wall) or by +-3e-17 m (random per bead) move the top
  // wall by up to 1.2e-17 m and the wall forces by up to 5.3e-12 relative against the
  // unperturbed run in these 5000 steps; LIGGGHTS differs by 2.6e-18 m and 1.4e-12. The bounds
  // are about four times the largest rounding spread.
  EXPECT_LT(dy_lg, 5e-17);
  EXPECT_LT(df_lg, 2e-11);
}

}  // namespace
}  // namespace gs::validation
