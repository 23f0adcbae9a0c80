#include "protocols/preparation.hpp"

#include <algorithm>
#include <type_traits>

#include "core/field_list.hpp"
#include "dem/observe/observables.hpp"
#include "protocols/stage_runner.hpp"

namespace gs::protocols {

using nlohmann::json;

json StageReport::to_json() const {
  return {{"stage", stage},   {"end", protocols::to_string(end)},
          {"reason", reason}, {"simulated_time_s", simulated_time},
          {"steps", steps},   {"wall_seconds", wall_seconds}};
}

namespace {

GS_DESCRIBE(StageCursor, start_time, steps_done, start_height, next_check, passed_checks,
            check_times, check_heights)

}  // namespace

json StageCursor::to_json() const {
  json j = json::object();
  fields(*this, [&j](const char* key, const auto& member) { j[key] = member; });
  return j;
}

StageCursor StageCursor::from_json(const json& j) {
  StageCursor c;
  fields(c, [&j](const char* key, auto& member) {
    member = j.at(key).get<std::remove_cvref_t<decltype(member)>>();
  });
  return c;
}

namespace {

/// A stage that runs for its planned duration or until its criterion holds.
template <class Params>
StageLoop stage_loop(const char* name, const Params& p) {
  StageLoop loop;
  loop.name = name;
  loop.duration = p.duration;
  loop.criterion = p.criterion;
  return loop;
}

dem::ServoLaw servo_law(Real stress, const ServoSettings& s) {
  dem::ServoLaw law;
  law.target_stress = stress;
  law.max_speed = s.max_speed;
  law.gain_p = s.gain_p;
  law.gain_i = s.gain_i;
  return law;
}

}  // namespace

StageReport run_compaction(dem::DemState& state, const CompactionParams& p, StageContext& ctx,
                           std::optional<StageCursor> resume) {
  StageLoop loop = stage_loop("compaction", p);
  loop.configure = [&p](dem::DemState& s, const StageCursor&) {
    s.walls[0].normal_law = servo_law(p.stress, p.servo);
    s.walls[1].normal_law = servo_law(p.stress, p.servo);
  };
  // The bottom wall's speed limit falls linearly from v_max to 0 over the stage (paper).
  loop.before_chunk = [&p](dem::DemState& s, Real stage_time) {
    if (auto* servo = std::get_if<dem::ServoLaw>(&s.walls[0].normal_law))
      servo->max_speed = p.servo.max_speed * std::max(0.0, 1.0 - stage_time / p.duration);
  };
  return run_stage_loop(state, loop, ctx, resume);
}

StageReport run_perturbation(dem::DemState& state, const PerturbationParams& p, StageContext& ctx,
                             std::optional<StageCursor> resume) {
  StageLoop loop = stage_loop("perturbation", p);
  loop.configure = [&p](dem::DemState& s, const StageCursor& cur) {
    dem::SineLaw sine;
    sine.base = s.walls[0].y;
    sine.amplitude = p.relative_amplitude * cur.start_height;
    sine.omega = p.omega;
    sine.t0 = s.time;
    s.walls[0].normal_law = sine;
    s.walls[1].normal_law = servo_law(p.stress, p.servo);
  };
  return run_stage_loop(state, loop, ctx, resume);
}

StageReport run_relaxation(dem::DemState& state, const RelaxationParams& p, StageContext& ctx,
                           std::optional<StageCursor> resume) {
  StageLoop loop = stage_loop("relaxation", p);
  loop.configure = [&p](dem::DemState& s, const StageCursor&) {
    s.walls[0].normal_law = dem::FixedLaw{};
    s.walls[1].normal_law = servo_law(p.stress, p.servo);
  };
  return run_stage_loop(state, loop, ctx, resume);
}

json SampleRecord::to_json() const {
  return {{"height_m", height},
          {"packing_fraction", packing_fraction},
          {"coordination", coordination},
          {"coordination_without_rattlers", coordination_without_rattlers},
          {"rattlers", rattlers},
          {"small_beads", small_beads},
          {"large_beads", large_beads},
          {"mass_kg", mass},
          {"stress_bottom_Pa", stress_bottom},
          {"stress_top_Pa", stress_top},
          {"kinetic_translational_J", kinetic_translational},
          {"kinetic_rotational_J", kinetic_rotational},
          {"elastic_energy_J", elastic_energy}};
}

SampleRecord record_sample(const dem::DemState& s) {
  SampleRecord r;
  r.height = s.walls[1].y - s.walls[0].y;
  r.packing_fraction = dem::packing_fraction(s);
  const dem::ContactCounts c = dem::count_contacts(s);
  r.coordination = c.coordination();
  r.coordination_without_rattlers = c.coordination_without_rattlers;
  r.rattlers = c.rattlers;
  const Real r_min = s.particles.radius.empty()
                         ? 0
                         : *std::min_element(s.particles.radius.begin(), s.particles.radius.end());
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    r.mass += s.particles.mass[k];
    (s.particles.radius[k] <= r_min * (1 + 1e-12) ? r.small_beads : r.large_beads) += 1;
  }
  const dem::WallStresses w = dem::wall_stresses(s);
  r.stress_bottom = w.normal[0];
  r.stress_top = w.normal[1];
  const dem::EnergyBreakdown e = dem::energy(s);
  r.kinetic_translational = e.translational;
  r.kinetic_rotational = e.rotational;
  r.elastic_energy = e.normal_elastic + e.tangential_elastic;
  return r;
}

}  // namespace gs::protocols
