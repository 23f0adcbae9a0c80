#include "protocols/ac_drive.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::protocols {

using nlohmann::json;

json AcStepRecord::to_json() const {
  return {{"omega_rad_s", omega},
          {"amplitude_m", amplitude},
          {"drive_strain", drive_strain},
          {"start_time_s", start_time},
          {"mean_height_m", mean_height},
          {"periods", periods},
          {"averaging_periods", averaging_periods},
          {"samples_per_period", samples_per_period},
          {"layer_beads", layer_beads},
          {"layer_mass_kg", layer_mass},
          {"sample_mass_kg", sample_mass},
          {"wall_seconds", wall_seconds},
          {"time_s", time},
          {"layer_height_m", layer_height},
          {"coordination", coordination},
          {"slipping_ratio", slipping_ratio},
          {"layer_kinetic_J", layer_kinetic},
          {"total_kinetic_J", total_kinetic},
          {"bottom_y_m", bottom_y},
          {"top_y_m", top_y},
          {"bottom_stress_Pa", bottom_stress},
          {"top_stress_Pa", top_stress},
          {"slab_y_m", slab_y}};
}

namespace {

/// Bead sets fixed at the start of a step, so that l(t), Z_c(t) and SCR(t) follow the same beads.
struct ProbeTags {
  std::vector<Index> bottom_section, top_section;
  std::vector<char> layer;
  std::vector<std::vector<Index>> slabs;
};

ProbeTags tag_probe(const dem::DemState& s, const ProbeLayout& layout) {
  const Real y0 = s.walls[0].y, ly = s.walls[1].y - s.walls[0].y;
  const Real half = 0.5 * layout.section_thickness;
  const Real y_low = y0 + layout.layer_bottom * ly, y_high = y0 + layout.layer_top * ly;
  ProbeTags t;
  t.layer.assign(s.particles.size(), 0);
  t.slabs.resize(std::max(1, layout.slabs));
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    const Real y = s.particles.position[k].y();
    if (std::abs(y - y_low) <= half) t.bottom_section.push_back(Index(k));
    if (std::abs(y - y_high) <= half) t.top_section.push_back(Index(k));
    if (y >= y_low && y < y_high) t.layer[k] = 1;
    const int slab =
        std::clamp(int((y - y0) / ly * double(t.slabs.size())), 0, int(t.slabs.size()) - 1);
    t.slabs[slab].push_back(Index(k));
  }
  if (t.bottom_section.empty() || t.top_section.empty())
    throw InputError(msg("AC step: the probe sections at ", layout.layer_bottom, " and ",
                         layout.layer_top,
                         " l_y hold no bead; use a thicker section_thickness "
                         "(now ",
                         layout.section_thickness, " m)"));
  return t;
}

Real mean_y(const dem::DemState& s, const std::vector<Index>& beads) {
  Real sum = 0;
  for (Index k : beads) sum += s.particles.position[k].y();
  return beads.empty() ? 0 : sum / Real(beads.size());
}

}  // namespace

AcStepRecord run_ac_step(dem::DemState& s, const AcStepParams& p, StageContext& ctx) {
  if (p.averaging_periods > p.periods || p.periods < 1 || p.samples_per_period < 2)
    throw InputError(msg("AC step: N = ", p.periods, ", N' = ", p.averaging_periods,
                         ", samples per period = ", p.samples_per_period,
                         ": expected N >= 1, N' <= N and at least 2 samples per period"));
  AcStepRecord r;
  r.omega = p.omega;
  r.amplitude = p.amplitude;
  r.periods = p.periods;
  r.averaging_periods = p.averaging_periods;
  r.samples_per_period = p.samples_per_period;
  r.start_time = s.time;
  const ProbeTags tags = tag_probe(s, p.probe);
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    r.sample_mass += s.particles.mass[k];
    if (tags.layer[k]) {
      ++r.layer_beads;
      r.layer_mass += s.particles.mass[k];
    }
  }
  r.slab_y.resize(tags.slabs.size());

  dem::ServoLaw servo;
  servo.target_stress = p.stress;
  servo.max_speed = p.servo.max_speed;
  servo.gain_p = p.servo.gain_p;
  servo.gain_i = p.servo.gain_i;
  s.walls[0].normal_law = servo;
  s.walls[1].normal_law = dem::SineLaw{s.walls[1].y, p.amplitude, p.omega, s.time, 0.0};

  const Real dt = s.settings.dt;
  const Real period = 2 * std::numbers::pi / p.omega;
  const std::int64_t samples = std::int64_t(p.periods) * p.samples_per_period;
  dem::Stepper stepper(s, ctx.threads);
  if (!s.forces_valid) stepper.evaluate_forces();
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t step_at = 0;
  for (std::int64_t k = 1; k <= samples; ++k) {
    if (ctx.stop_requested()) break;
    // Sample k sits at the step nearest to k T / samples_per_period after the start.
    const std::int64_t target = std::llround(Real(k) * period / p.samples_per_period / dt);
    if (target > step_at) step_at += stepper.run(target - step_at, ctx.stop);
    r.time.push_back(s.time);
    r.layer_height.push_back(mean_y(s, tags.top_section) - mean_y(s, tags.bottom_section));
    const dem::ContactCounts c = dem::count_contacts(s, &tags.layer);
    r.coordination.push_back(c.coordination());
    r.slipping_ratio.push_back(c.slipping_ratio());
    Real ke_layer = 0, ke_total = 0;
    for (std::size_t b = 0; b < s.particles.size(); ++b) {
      const Real ke = 0.5 * s.particles.mass[b] * s.particles.velocity[b].squaredNorm();
      ke_total += ke;
      if (tags.layer[b]) ke_layer += ke;
    }
    r.layer_kinetic.push_back(ke_layer);
    r.total_kinetic.push_back(ke_total);
    r.bottom_y.push_back(s.walls[0].y);
    r.top_y.push_back(s.walls[1].y);
    const dem::WallStresses w = dem::wall_stresses(s);
    r.bottom_stress.push_back(w.normal[0]);
    r.top_stress.push_back(w.normal[1]);
    for (std::size_t slab = 0; slab < tags.slabs.size(); ++slab)
      r.slab_y[slab].push_back(mean_y(s, tags.slabs[slab]));
    if (ctx.progress && k % p.samples_per_period == 0)
      ctx.progress({"ac_step", double(k) / double(samples), s.time - r.start_time, 0});
  }
  // <l_y> over the averaging window (the last N' periods).
  const std::size_t first =
      r.time.size() -
      std::min<std::size_t>(r.time.size(), std::size_t(p.averaging_periods) * p.samples_per_period);
  Real sum = 0;
  for (std::size_t k = first; k < r.time.size(); ++k) sum += r.top_y[k] - r.bottom_y[k];
  r.mean_height = r.time.size() > first ? sum / Real(r.time.size() - first) : 0;
  r.drive_strain = r.mean_height > 0 ? p.amplitude / r.mean_height : 0;
  // Leave the top wall at rest at its base position (the drive ends at a whole period).
  s.walls[1].normal_law = dem::FixedLaw{};
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<AcStepRecord> run_sweep(
    dem::DemState& s, const AcStepParams& base, const std::vector<Real>& omegas, StageContext& ctx,
    const std::function<void(std::size_t, const AcStepRecord&)>& on_step) {
  std::vector<AcStepRecord> out;
  for (std::size_t k = 0; k < omegas.size() && !ctx.stop_requested(); ++k) {
    AcStepParams p = base;
    p.omega = omegas[k];
    out.push_back(run_ac_step(s, p, ctx));
    if (on_step && !ctx.stop_requested()) on_step(k, out.back());
  }
  return out;
}

std::vector<Real> linear_frequency_plan(Real first, Real last, Real step) {
  if (!(step > 0) || !(last >= first))
    throw InputError(msg("frequency plan ", first, " to ", last, " by ", step,
                         ": expected first <= last and a positive step"));
  std::vector<Real> plan;
  const std::int64_t n = std::int64_t(std::floor((last - first) / step + 1e-9)) + 1;
  for (std::int64_t k = 0; k < n; ++k) plan.push_back(first + Real(k) * step);
  return plan;
}

void override_friction(dem::DemState& s, Real friction) {
  if (friction < 0) throw InputError(msg("friction = ", friction, ": expected at least 0"));
  s.material.friction = friction;
  s.forces_valid = false;
}

}  // namespace gs::protocols
