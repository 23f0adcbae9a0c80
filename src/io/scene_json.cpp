#include "io/scene_json.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <unordered_map>

#include "core/threads.hpp"
#include "dem/build/random_packing.hpp"
#include "dem/integrate/time_step_rule.hpp"
#include "io/material_json.hpp"
#include "io/scene_contacts.hpp"

namespace gs::io {

using namespace gs::dem;

Json read_json_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(msg(file, " is a directory, expected a JSON file"));
  std::ifstream in(file);
  if (!in) throw InputError(msg(file, ": cannot open the file for reading"));
  try {
    return Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw InputError(msg(file, ": not valid JSON: ", e.what()));
  }
}

MotionLaw parse_motion(JsonReader& r, Real position, Real t0, bool allow_servo) {
  std::vector<std::string> types = {"fixed", "constant_velocity", "ramp", "sine", "triangle"};
  if (allow_servo) types.push_back("servo");
  const std::string type = r.choice("type", types);
  MotionLaw law;
  if (type == "fixed") {
    law = FixedLaw{};
  } else if (type == "constant_velocity") {
    law = ConstantVelocityLaw{r.number("start", position), r.required_number("velocity"),
                              r.number("t0", t0)};
  } else if (type == "ramp") {
    RampLaw ramp{r.numbers("times", 2), r.numbers("positions", 2)};
    if (ramp.times.size() != ramp.positions.size())
      r.fail("positions", msg(ramp.positions.size(), " values"),
             msg(ramp.times.size(), " values, one per entry of times"));
    for (std::size_t k = 1; k < ramp.times.size(); ++k)
      if (!(ramp.times[k] > ramp.times[k - 1]))
        r.fail("times", msg("times[", k, "] = ", ramp.times[k]), "strictly increasing times");
    law = ramp;
  } else if (type == "sine") {
    law =
        SineLaw{r.number("base", position), r.required_number("amplitude", 0),
                r.positive_number("omega", std::nullopt), r.number("t0", t0), r.number("phase", 0)};
  } else if (type == "triangle") {
    law = TriangleLaw{r.number("start", position), r.required_number("velocity"),
                      r.positive_number("leg_time", std::nullopt), r.number("t0", t0)};
  } else {
    ServoLaw servo;
    servo.target_stress = r.positive_number("target_stress", std::nullopt);
    servo.max_speed = r.positive_number("max_speed", servo.max_speed);
    servo.gain_p = r.positive_number("gain_p", servo.gain_p);
    servo.gain_i = r.number("gain_i", servo.gain_i, 0);
    law = servo;
  }
  r.finish();
  return law;
}

namespace {

void parse_wall(JsonReader& r, Wall& w, bool top, Real t0) {
  w.y = r.required_number("y");
  // The velocity of the state: it acts in the set-up evaluation's damping, and a servo wall
  // takes its first step at it; a prescribed law sets its own from the first step on.
  w.velocity_y = r.number("velocity_y", 0);
  w.velocity_x = r.number("velocity_x", 0);
  if (auto motion = r.object("motion")) w.normal_law = parse_motion(*motion, w.y, t0, true);
  if (auto motion = r.object("tangential_motion"))
    w.tangential_law = parse_motion(*motion, w.x, t0, false);
  r.finish();
  (void)top;
}

void parse_particles(const Json& list, const std::string& path, DemState& s) {
  std::unordered_map<std::int64_t, std::size_t> index_of_id;
  for (std::size_t k = 0; k < list.size(); ++k) {
    JsonReader b(list[k], msg(path, "[", k, "]"));
    const auto id = b.integer("id", std::int64_t(k), 0, std::numeric_limits<std::int64_t>::max());
    // Outputs and error messages name beads by id: two beads with one id cannot be told apart.
    if (const auto [at, fresh] = index_of_id.emplace(id, k); !fresh)
      b.fail("id", msg(id), msg("an id no other bead has (", path, "[", at->second, "] has it)"));
    const Real radius = b.positive_number("radius", std::nullopt);
    if (!b.has("position")) b.fail("position", "nothing", "an array of 3 numbers (required)");
    const Vec3 x = b.vec3("position", Vec3::Zero());
    const Vec3 v = b.vec3("velocity", Vec3::Zero());
    const Vec3 w = b.vec3("angular_velocity", Vec3::Zero());
    b.finish();
    if (x.y() <= s.walls[0].y || x.y() >= s.walls[1].y)
      b.fail("position", msg("y = ", x.y()),
             msg("a centre between the walls (", s.walls[0].y, ", ", s.walls[1].y, ")"));
    s.particles.add(id, radius, s.material.density, x, v, w);
  }
}

void parse_generator(JsonReader& g, DemState& s) {
  g.choice("type", {"random"});
  RandomPackingSpec spec;
  spec.count = g.required_integer("count", 0, 10'000'000);
  spec.radius_small = g.positive_number("radius_small", spec.radius_small);
  spec.radius_large = g.positive_number("radius_large", spec.radius_large);
  spec.mass_fraction_small = g.number("mass_fraction_small", spec.mass_fraction_small, 0, 1);
  spec.seed = std::uint64_t(g.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  spec.y_low = g.number("y_low", s.walls[0].y);
  spec.y_high = g.number("y_high", s.walls[1].y);
  // Beads inserted outside the walls would fail the first step: the range is an input error.
  const std::string between =
      msg("a height between the walls, in [", s.walls[0].y, ", ", s.walls[1].y, "] m");
  if (spec.y_low < s.walls[0].y || spec.y_low > s.walls[1].y)
    g.fail("y_low", msg(spec.y_low), between);
  if (spec.y_high < s.walls[0].y || spec.y_high > s.walls[1].y)
    g.fail("y_high", msg(spec.y_high), between);
  if (!(spec.y_high > spec.y_low))
    g.fail("y_high", msg(spec.y_high), msg("a value above y_low = ", spec.y_low));
  g.finish();
  insert_random_packing(s, spec);
}

}  // namespace

Scene parse_scene(const Json& document) {
  JsonReader root(document, "");
  Scene scene;
  DemState& s = scene.state;
  scene.description = root.string("description", "");
  if (auto m = root.object("material")) parse_material(*m, s.material);
  if (auto b = root.object("box")) {
    const Real lx = b->positive_number("lx", 1e-2), lz = b->positive_number("lz", 1e-2);
    b->finish();
    s.box = PeriodicBox(lx, lz);
  }
  s.settings.dt = root.positive_number("dt", s.settings.dt);
  s.settings.skin = root.positive_number("skin", s.settings.skin);
  s.settings.gravity = root.vec3("gravity", s.settings.gravity);
  s.settings.overlap_limit = root.positive_number("overlap_limit", s.settings.overlap_limit);
  if (s.settings.overlap_limit > 1)
    root.fail("overlap_limit", msg(s.settings.overlap_limit), "a fraction of the radius in (0, 1]");
  s.time = root.number("start_time", 0);

  auto walls = root.object("walls", false);
  auto bottom = walls->object("bottom", false);
  auto top = walls->object("top", false);
  parse_wall(*bottom, s.walls[0], false, s.time);
  parse_wall(*top, s.walls[1], true, s.time);
  walls->finish();
  if (!(s.walls[1].y > s.walls[0].y))
    top->fail("y", msg(s.walls[1].y), msg("a top wall above the bottom wall at ", s.walls[0].y));

  const bool explicit_list = root.has("particles"), generated = root.has("generator");
  if (explicit_list == generated)
    root.fail(explicit_list ? "generator" : "particles", explicit_list ? "both" : "neither",
              "exactly one of \"particles\" (explicit list) and \"generator\"");
  if (explicit_list) parse_particles(root.array("particles"), "particles", s);
  if (generated) {
    auto generator = root.object("generator", false);
    parse_generator(*generator, s);
  }
  parse_bead_references(root, s);

  if (const auto rule = time_step_rule(s); rule && s.settings.dt > rule->refused())
    root.fail("dt", seconds_text(s.settings.dt), time_step_limit_text(*rule));
  if (root.has("steps") == root.has("end_time"))
    root.fail("steps", root.has("steps") ? "both steps and end_time" : "neither",
              "exactly one of \"steps\" and \"end_time\"");
  if (root.has("steps"))
    scene.steps = root.required_integer("steps", 0, std::numeric_limits<std::int64_t>::max());
  else
    scene.steps = std::llround((root.required_number("end_time", s.time) - s.time) / s.settings.dt);
  scene.threads = int(root.integer("threads", 1, 1, max_worker_threads()));
  if (auto out = root.object("output")) {
    scene.output.directory = out->string("directory", "");
    scene.output.every = out->integer("every", 0, 0, std::numeric_limits<std::int64_t>::max());
    scene.output.particles = out->boolean("particles", true);
    scene.output.walls = out->boolean("walls", true);
    scene.output.contacts = out->boolean("contacts", false);
    scene.output.bead_forces = out->boolean("bead_forces", false);
    out->finish();
  }
  root.finish();
  return scene;
}

Scene load_scene(const std::string& file) {
  const Json document = read_json_file(file);
  try {
    return parse_scene(document);
  } catch (const InputError& e) {
    throw InputError(msg(file, ": ", e.what()));
  }
}

}  // namespace gs::io
