// Scene fields that refer to beads by id (io/scene_contacts.hpp): tangential histories, wall
// velocities, external forces and force constraints. Every bad input names its JSON path; the
// stepper evaluates a given state without advancing its history; loads act as LIGGGHTS' fix
// addforce / fix setforce; and a scene written from a state reads back to the same state.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/contact/mixing.hpp"
#include "dem/material.hpp"
#include "dem/observe/contact_report.hpp"
#include "dem/stepper.hpp"
#include "io/hdf5/checkpoint.hpp"
#include "io/scene_json.hpp"
#include "io/scene_writer.hpp"
#include "test_state.hpp"

namespace gs::io {
namespace {

using namespace gs::dem;

/// Three beads (r = 0.3 mm): 0 and 1 overlapping by 2 um along x, bead 2 pressed 1 um into the
/// bottom wall, far from both; box 4 mm, walls at y = 0 and 4 mm.
Json three_beads() {
  return Json::parse(R"({
    "material": {"friction": 0.22, "rolling_friction": 0.01, "air_damping": 0},
    "box": {"lx": 4e-3, "lz": 4e-3},
    "walls": {"bottom": {"y": 0.0}, "top": {"y": 4e-3}},
    "particles": [
      {"id": 10, "radius": 3e-4, "position": [1e-3, 2e-3, 1e-3]},
      {"id": 11, "radius": 3e-4, "position": [1.598e-3, 2e-3, 1e-3]},
      {"id": 12, "radius": 3e-4, "position": [3e-3, 2.99e-4, 3e-3]}
    ],
    "steps": 0
  })");
}

/// The InputError message of parsing `doc` (empty if it parses).
std::string error_of(const Json& doc) {
  try {
    (void)parse_scene(doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const Json& doc, const std::string& path, const std::string& detail = "") {
  const std::string e = error_of(doc);
  EXPECT_NE(e.find(path + ":"), std::string::npos)
      << "expected an error at " << path << ", got '" << e << "'";
  if (!detail.empty()) {
    EXPECT_NE(e.find(detail), std::string::npos) << e;
  }
}

Json with(Json doc, const std::string& key, const Json& value) {
  doc[key] = value;
  return doc;
}

TEST(SceneContacts, BadTangentialHistoriesNameTheirPath) {
  const Json base = three_beads();
  const auto history = [&](const Json& entries) {
    return with(base, "tangential_history", entries);
  };
  expect_error(history(Json::object()), "tangential_history", "expected an array");
  expect_error(history(Json::parse(R"([{"j": 11, "xi": [0, 0, 0]}])")), "tangential_history[0].i");
  expect_error(history(Json::parse(R"([{"i": 99, "j": 11, "xi": [0, 0, 0]}])")),
               "tangential_history[0].i", "the id of a bead");
  expect_error(history(Json::parse(R"([{"i": 1.5, "j": 11, "xi": [0, 0, 0]}])")),
               "tangential_history[0].i", "a bead id");
  expect_error(history(Json::parse(R"([{"i": 10, "xi": [0, 0, 0]}])")),
               "tangential_history[0].wall", "exactly one of");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 11, "wall": "top", "xi": [0, 0, 0]}])")),
               "tangential_history[0].j", "exactly one of");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 11}])")), "tangential_history[0].xi",
               "required");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 11, "xi": [0, 0]}])")),
               "tangential_history[0].xi", "3 numbers");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 10, "xi": [0, 0, 0]}])")),
               "tangential_history[0].j", "another bead");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 12, "xi": [1e-9, 0, 0]}])")),
               "tangential_history[0].j", "touching");
  expect_error(
      history(Json::parse(
          R"([{"i": 10, "j": 11, "xi": [0, 0, 1e-9]}, {"i": 11, "j": 10, "xi": [0, 0, 1e-9]}])")),
      "tangential_history[1].j", "one history per contact");
  expect_error(history(Json::parse(R"([{"i": 12, "wall": "side", "xi": [0, 0, 0]}])")),
               "tangential_history[0].wall", "\"bottom\", \"top\"");
  expect_error(history(Json::parse(R"([{"i": 12, "wall": "top", "xi": [1e-9, 0, 0]}])")),
               "tangential_history[0].wall", "touches");
  expect_error(
      history(Json::parse(
          R"([{"i": 12, "wall": "bottom", "xi": [1e-9, 0, 0]}, {"i": 12, "wall": "bottom", "xi": [1e-9, 0, 0]}])")),
      "tangential_history[1].wall", "one history per contact");
  expect_error(history(Json::parse(R"([{"i": 10, "j": 11, "xi": [0, 0, 1e-9], "k": 1}])")),
               "tangential_history[0].k", "unknown field");
  Json frictionless = history(Json::parse(R"([{"i": 10, "j": 11, "xi": [0, 0, 1e-9]}])"));
  frictionless["material"]["friction"] = 0;
  expect_error(frictionless, "tangential_history", "friction is 0");
  Json twins = history(Json::parse(R"([{"i": 10, "j": 11, "xi": [0, 0, 1e-9]}])"));
  twins["particles"][2]["id"] = 10;
  expect_error(twins, "particles[2].id", "an id no other bead has");
}

TEST(SceneContacts, BadLoadsAndWallVelocitiesNameTheirPath) {
  const Json base = three_beads();
  expect_error(with(base, "external_forces", 3), "external_forces", "an array");
  expect_error(with(base, "external_forces", Json::parse(R"([{"ids": [], "force": [0, 0, 0]}])")),
               "external_forces[0].ids", "non-empty");
  expect_error(
      with(base, "external_forces", Json::parse(R"([{"ids": [10, 10], "force": [0, 1, 0]}])")),
      "external_forces[0].ids[1]", "each id once");
  expect_error(
      with(base, "external_forces", Json::parse(R"([{"ids": [10, 5], "force": [0, 1, 0]}])")),
      "external_forces[0].ids[1]", "the id of a bead");
  expect_error(with(base, "external_forces", Json::parse(R"([{"ids": [10]}])")),
               "external_forces[0].force", "required");
  expect_error(
      with(base, "external_forces", Json::parse(R"([{"ids": [10], "force": [0, "a", 0]}])")),
      "external_forces[0].force", "3 finite numbers");
  expect_error(with(base, "external_forces", Json::parse(R"([{"force": [0, 1, 0]}])")),
               "external_forces[0].ids", "required");
  expect_error(with(base, "force_constraints", Json::parse(R"([{"ids": [10], "components": []}])")),
               "force_constraints[0].components", "non-empty");
  expect_error(
      with(base, "force_constraints", Json::parse(R"([{"ids": [10], "components": ["x", "w"]}])")),
      "force_constraints[0].components[1]", "\"x\", \"y\", \"z\"");
  expect_error(
      with(base, "force_constraints", Json::parse(R"([{"ids": [10], "components": ["y", "y"]}])")),
      "force_constraints[0].components[1]", "distinct");
  expect_error(
      with(base, "force_constraints", Json::parse(R"([{"ids": [10], "components": "x"}])")),
      "force_constraints[0].components", "an array");
  expect_error(with(base, "force_constraints", Json::parse(R"([{"ids": [10]}])")),
               "force_constraints[0].components", "required");
  Json wall = base;
  wall["walls"]["top"]["velocity_y"] = "fast";
  expect_error(wall, "walls.top.velocity_y", "a number");
  wall = base;
  wall["walls"]["bottom"]["velocity_x"] = Json::array({1});
  expect_error(wall, "walls.bottom.velocity_x", "a number");
  Json output = base;
  output["output"] = {{"directory", "x"}, {"contacts", 1}};
  expect_error(output, "output.contacts", "true or false");
  output["output"] = {{"directory", "x"}, {"bead_forces", "yes"}};
  expect_error(output, "output.bead_forces", "true or false");
}

TEST(SceneContacts, HistoryGivenEitherWayRoundIsTheSameState) {
  Json a = three_beads(), b = three_beads();
  a["tangential_history"] = Json::parse(R"([{"i": 10, "j": 11, "xi": [0, 1e-9, -2e-9]}])");
  b["tangential_history"] = Json::parse(R"([{"i": 11, "j": 10, "xi": [0, -1e-9, 2e-9]}])");
  const DemState sa = parse_scene(a).state, sb = parse_scene(b).state;
  ASSERT_EQ(sa.pairs.size(), 1u);
  EXPECT_EQ(sa.pairs.i, sb.pairs.i);
  EXPECT_EQ(sa.pairs.j, sb.pairs.j);
  EXPECT_EQ(sa.pairs.tangential_displacement, sb.pairs.tangential_displacement);
  // Slot 0 is bead 10: stored as given.
  EXPECT_EQ(sa.pairs.tangential_displacement[0], Vec3(0, 1e-9, -2e-9));
}

/// The spring a history of (0, 1e-9, 0) gives two beads of the three-bead scene, and the wall.
TEST(SceneContacts, EvaluationUsesTheHistoryAsGivenAndKeepsIt) {
  Json doc = three_beads();
  doc["material"]["restitution"] = 1.0;                // no damping: F_t = -k_t xi exactly
  doc["particles"][0]["velocity"] = {0.0, 0.0, 0.01};  // would advance xi by v dt in a step
  doc["tangential_history"] = Json::parse(
      R"([{"i": 10, "j": 11, "xi": [0, 1e-9, 0]}, {"i": 12, "wall": "bottom", "xi": [2e-9, 0, 0]}])");
  Scene scene = parse_scene(doc);
  DemState& s = scene.state;
  Stepper stepper(s, 1);
  stepper.set_record_contacts(true);
  stepper.evaluate_forces();
  const ContactConstants c = make_contact_constants(s.material);
  const Real delta = 2e-6, r = 3e-4;
  const Real k_t = c.shear_to_normal * (4.0 / 3.0) * c.effective_youngs *
                   std::sqrt(effective_radius(r, r) * delta);
  const std::vector<ContactReportRow> rows =
      contact_report(s, stepper.candidates(), stepper.contact_record());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].tangential_force.y(), -k_t * 1e-9, 1e-12 * k_t * 1e-9);
  EXPECT_EQ(rows[0].xi, Vec3(0, 1e-9, 0));
  EXPECT_NEAR(rows[0].overlap, delta, 1e-15);
  EXPECT_EQ(rows[1].wall, int(bottom));
  const Real k_t_wall = c.shear_to_normal * (4.0 / 3.0) * c.effective_youngs * std::sqrt(r * 1e-6);
  EXPECT_NEAR(rows[1].tangential_force.x(), -k_t_wall * 2e-9, 1e-9 * k_t_wall * 2e-9);
  // The state's histories are those given; evaluating again gives the same bits.
  EXPECT_EQ(s.pairs.tangential_displacement[0], Vec3(0, 1e-9, 0));
  EXPECT_EQ(s.wall_contacts.tangential_displacement[bottom][2], Vec3(2e-9, 0, 0));
  const std::vector<Vec3> first = s.particles.force;
  stepper.evaluate_forces();
  EXPECT_EQ(s.particles.force, first);
  // The per-bead contact sums (no air damping, gravity or loads here) are the forces.
  EXPECT_EQ(stepper.contact_record().contact_force, s.particles.force);
  EXPECT_EQ(stepper.contact_record().contact_torque, s.particles.torque);
}

TEST(SceneContacts, WallVelocityActsInTheSetUpDampingAndTheServosFirstStep) {
  Json doc = three_beads();
  doc["tangential_history"] = Json::array();
  Scene still = parse_scene(doc);
  doc["walls"]["bottom"]["velocity_y"] = 0.01;
  Scene moving = parse_scene(doc);
  Stepper(still.state, 1).evaluate_forces();
  Stepper(moving.state, 1).evaluate_forces();
  // A floor moving into the bead adds normal damping gamma_n v (upwards on the bead).
  const ContactConstants c = make_contact_constants(moving.state.material);
  const ContactCoefficients cc = wall_coefficients(c, 3e-4, moving.state.particles.mass[2]);
  const Real gamma_n = cc.damping * std::pow(1e-6, 0.25);
  EXPECT_NEAR(moving.state.particles.force[2].y() - still.state.particles.force[2].y(),
              gamma_n * 0.01, 1e-9 * gamma_n * 0.01);

  // A servo wall takes its first step at the given velocity.
  doc = three_beads();
  doc["walls"]["top"]["motion"] = {{"type", "servo"}, {"target_stress", 1e5}, {"max_speed", 1.0}};
  doc["walls"]["top"]["velocity_y"] = -0.25;
  doc["steps"] = 1;
  Scene servo = parse_scene(doc);
  Stepper stepper(servo.state, 1);
  stepper.run(1);
  EXPECT_NEAR(servo.state.walls[top].y, 4e-3 - 0.25 * servo.state.settings.dt, 1e-18);
}

TEST(SceneContacts, ExternalForceAndConstraintActAsAddforceAndSetforce) {
  // One free bead: a constant force accelerates it at F/m; a y constraint holds it against
  // gravity while x stays free.
  Json doc = Json::parse(R"({
    "material": {"air_damping": 0},
    "box": {"lx": 4e-3, "lz": 4e-3},
    "walls": {"bottom": {"y": 0.0}, "top": {"y": 4e-3}},
    "particles": [{"id": 0, "radius": 3e-4, "position": [2e-3, 2e-3, 2e-3]},
                  {"id": 1, "radius": 3e-4, "position": [1e-3, 1e-3, 1e-3]}],
    "gravity": [0, -9.81, 0],
    "external_forces": [{"ids": [0, 1], "force": [1e-6, 0, 0]}, {"ids": [1], "force": [0, 0, 2e-6]}],
    "force_constraints": [{"ids": [0], "components": ["y"]}],
    "steps": 1000
  })");
  Scene scene = parse_scene(doc);
  DemState& s = scene.state;
  Stepper(s, 1).run(scene.steps);
  const Real t = 1000 * s.settings.dt, m = s.particles.mass[0];
  EXPECT_NEAR(s.particles.velocity[0].x(), 1e-6 / m * t, 1e-12);
  EXPECT_EQ(s.particles.velocity[0].y(), 0.0);
  EXPECT_EQ(s.particles.position[0].y(), 2e-3);
  EXPECT_EQ(s.particles.force[0].y(), 0.0);
  EXPECT_NEAR(s.particles.velocity[1].y(), -9.81 * t, 1e-12);
  EXPECT_NEAR(s.particles.velocity[1].z(), 2e-6 / m * t, 1e-12);
}

TEST(SceneContacts, ZeroLoadsGiveTheBitsOfNoLoadsForAnyThreadCount) {
  // A packing with a zero external force on every bead steps the loaded bead pass; it must
  // give the bits of the unloaded one, with 1 and 2 threads.
  Json doc = Json::parse(R"({
    "material": {"friction": 0.22, "rolling_friction": 0.01},
    "box": {"lx": 3.5e-3, "lz": 3.5e-3},
    "walls": {"bottom": {"y": 0.0}, "top": {"y": 1.2e-2, "motion": {"type": "servo",
              "target_stress": 5e4, "max_speed": 2, "gain_p": 0.5}}},
    "generator": {"type": "random", "count": 300, "seed": 3},
    "gravity": [0, -2e4, 0],
    "steps": 5000
  })");
  Scene plain = parse_scene(doc);
  Json ids = Json::array();
  for (int k = 0; k < 300; ++k) ids.push_back(k);
  doc["external_forces"] = {{{"ids", ids}, {"force", {0.0, 0.0, 0.0}}}};
  Scene loaded1 = parse_scene(doc), loaded2 = parse_scene(doc);
  ASSERT_FALSE(loaded1.state.loads.empty());
  Stepper(plain.state, 1).run(plain.steps);
  Stepper(loaded1.state, 1).run(plain.steps);
  Stepper(loaded2.state, 2).run(plain.steps);
  EXPECT_EQ(plain.state.particles.position, loaded1.state.particles.position);
  EXPECT_EQ(plain.state.particles.velocity, loaded1.state.particles.velocity);
  EXPECT_EQ(loaded1.state.particles.position, loaded2.state.particles.position);
  EXPECT_EQ(loaded1.state.particles.angular_velocity, loaded2.state.particles.angular_velocity);
  EXPECT_EQ(plain.state.walls[top].y, loaded2.state.walls[top].y);
}

TEST(SceneContacts, ASceneWrittenFromAStateReadsBackToIt) {
  Json doc = three_beads();
  doc["tangential_history"] = Json::parse(
      R"([{"i": 11, "j": 10, "xi": [0, 1e-9, 0]}, {"i": 12, "wall": "bottom", "xi": [2e-9, 0, 0]}])");
  doc["external_forces"] = Json::parse(R"([{"ids": [10, 12], "force": [0, -1e-3, 0]}])");
  doc["force_constraints"] = Json::parse(R"([{"ids": [11], "components": ["x", "z"]}])");
  doc["walls"]["top"]["velocity_y"] = -0.5;
  const DemState a = parse_scene(doc).state;
  const Json written = scene_json(a, 0, 1, "round trip");
  const DemState b = parse_scene(written).state;
  EXPECT_EQ(a.pairs.i, b.pairs.i);
  EXPECT_EQ(a.pairs.j, b.pairs.j);
  EXPECT_EQ(a.pairs.tangential_displacement, b.pairs.tangential_displacement);
  EXPECT_EQ(a.wall_contacts.tangential_displacement[0], b.wall_contacts.tangential_displacement[0]);
  EXPECT_EQ(a.loads.external_force, b.loads.external_force);
  EXPECT_EQ(a.loads.zeroed_force_axes, b.loads.zeroed_force_axes);
  EXPECT_EQ(a.walls[top].velocity_y, b.walls[top].velocity_y);
  EXPECT_EQ(written["external_forces"].size(), 1u);  // beads with one force form one entry
  EXPECT_EQ(scene_json(b, 0, 1, "round trip"), written);
}

TEST(SceneContacts, ACheckpointRefusesAStateWithLoads) {
  Json doc = three_beads();
  doc["external_forces"] = Json::parse(R"([{"ids": [10], "force": [0, -1e-3, 0]}])");
  const DemState s = parse_scene(doc).state;
  test::ScratchDir dir("scene_loads_checkpoint");
  try {
    write_checkpoint(dir.file("c.h5"), s);
    ADD_FAILURE() << "a state with loads was checkpointed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("external forces or force constraints"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gs::io
