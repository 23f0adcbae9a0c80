#include "protocols/ac_drive.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/steady_state.hpp"
#include "core/enum_names.hpp"
#include "core/error.hpp"
#include "dem/observe/observables.hpp"
#include "dem/walls/wall_motion.hpp"

namespace gs::protocols {

namespace {
constexpr EnumName<BottomBoundary> kBoundaryNames[] = {
    {BottomBoundary::period_servo, "period_servo"},
    {BottomBoundary::reference_servo, "reference_servo"},
    {BottomBoundary::fixed, "fixed"}};
}  // namespace

const char* to_string(BottomBoundary b) {
  return enum_name(kBoundaryNames, b);
}

BottomBoundary bottom_boundary_from_string(const std::string& name) {
  if (const auto b = enum_from_name(kBoundaryNames, name)) return *b;
  throw InputError(
      msg("bottom boundary \"", name, "\": expected period_servo, reference_servo or fixed"));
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

Real mean_y(const dem::LiveState& live, const std::vector<Index>& beads) {
  Real sum = 0;
  for (Index k : beads) sum += live.position(std::size_t(k)).y();
  return beads.empty() ? 0 : sum / Real(beads.size());
}

/// Records the step's samples from inside the run: sample k (1 ... N samples_per_period) is taken
/// at the step nearest to k T / samples_per_period after the step's start.
class AcSampler final : public dem::RunObserver {
 public:
  AcSampler(const AcStepParams& p, const ProbeTags& tags, AcStepRecord& record,
            std::int64_t start_step, Real dt, StageContext& context)
      : p_(p), tags_(tags), r_(record), start_step_(start_step), context_(context) {
    samples_ = std::int64_t(p.periods) * p.samples_per_period;
    steps_per_sample_ = 2 * std::numbers::pi / p.omega / p.samples_per_period / dt;
    r_.slab_y.resize(tags.slabs.size());
  }

  /// The step of the last sample, relative to the start: the run's length.
  std::int64_t steps() const { return target(samples_) - start_step_; }
  std::int64_t next_step() const override { return target(k_); }

  bool observe(const dem::LiveState& live) override {
    // Several samples fall on one step only when a sample interval is under half a step.
    while (k_ <= samples_ && target(k_) == live.state().step) {
      record(live);
      if (k_ % p_.samples_per_period == 0) {
        if (context_.progress)
          context_.progress(
              {"ac_step", double(k_) / double(samples_), live.state().time - r_.start_time, 0});
        if (settled(k_ / p_.samples_per_period)) {
          r_.settled = true;
          return false;
        }
      }
      ++k_;
    }
    return k_ <= samples_;
  }

 private:
  /// The steady-state test at the end of period `done`.
  bool settled(std::int64_t done) const {
    const SteadyStateEnd& e = p_.steady_state;
    if (!e.enabled || done >= p_.periods ||
        done < std::max<std::int64_t>(
                   {e.min_periods, p_.averaging_periods, 2 * std::int64_t(e.window_periods)}))
      return false;
    const std::size_t window = std::size_t(e.window_periods) * std::size_t(p_.samples_per_period);
    return analysis::settling(r_.time, r_.layer_height, p_.omega, window, e.tolerance).settled;
  }

  std::int64_t target(std::int64_t k) const {
    return start_step_ + std::max<std::int64_t>(1, std::llround(Real(k) * steps_per_sample_));
  }

  void record(const dem::LiveState& live) {
    const dem::DemState& s = live.state();
    r_.time.push_back(s.time);
    r_.layer_height.push_back(mean_y(live, tags_.top_section) - mean_y(live, tags_.bottom_section));
    const dem::ContactCounts c = dem::count_pair_contacts(live, tags_.layer);
    r_.coordination.push_back(c.coordination());
    r_.slipping_ratio.push_back(c.slipping_ratio());
    Real ke_layer = 0, ke_total = 0;
    for (std::size_t b = 0; b < live.size(); ++b) {
      const Real ke = 0.5 * s.particles.mass[b] * live.velocity(b).squaredNorm();
      ke_total += ke;
      if (tags_.layer[b]) ke_layer += ke;
    }
    r_.layer_kinetic.push_back(ke_layer);
    r_.total_kinetic.push_back(ke_total);
    r_.bottom_y.push_back(s.walls[0].y);
    r_.top_y.push_back(s.walls[1].y);
    const dem::WallStresses w = dem::wall_stresses(s);
    r_.bottom_stress.push_back(w.normal[0]);
    r_.top_stress.push_back(w.normal[1]);
    for (std::size_t slab = 0; slab < tags_.slabs.size(); ++slab)
      r_.slab_y[slab].push_back(mean_y(live, tags_.slabs[slab]));
  }

  const AcStepParams& p_;
  const ProbeTags& tags_;
  AcStepRecord& r_;
  std::int64_t start_step_;
  StageContext& context_;
  std::int64_t samples_ = 0;
  Real steps_per_sample_ = 0;
  std::int64_t k_ = 1;  // the next sample
};

/// The bottom wall's law for the step's drive, carrying the controller state over from the
/// previous step when it had the same law.
void set_bottom_law(dem::DemState& s, const AcStepParams& p, BottomBoundary kind,
                    Real period_steps) {
  dem::Wall& bottom = s.walls[0];
  if (kind == BottomBoundary::fixed) {
    bottom.normal_law = dem::FixedLaw{};
  } else if (kind == BottomBoundary::reference_servo) {
    dem::ServoLaw servo;
    if (const auto* before = std::get_if<dem::ServoLaw>(&bottom.normal_law))
      servo.integral = before->integral;
    servo.target_stress = p.stress;
    servo.max_speed = p.boundary.reference.max_speed;
    servo.gain_p = p.boundary.reference.gain_p;
    servo.gain_i = p.boundary.reference.gain_i;
    bottom.normal_law = servo;
  } else {
    const Real modulus = dem::affine_p_wave_modulus(s);
    if (!(modulus > 0))
      throw NumericalError(msg("AC step at omega = ", p.omega, " rad/s (t = ", s.time,
                               " s): no bead pair touches, the sample is not confined"));
    dem::PeriodServoLaw servo;
    Real mean = dem::wall_normal_stress(bottom, 0, s.box);
    if (const auto* before = std::get_if<dem::PeriodServoLaw>(&bottom.normal_law)) {
      servo.integral = before->integral;
      mean = before->mean_stress();
    }
    // The wall cannot learn the sample's mean stress faster than a wave crosses the sample:
    // above the first lambda/2 resonance (T < 2 l_y / c) the gains fall with T, so that the
    // loop's response time never drops below two transits (with the transit delay a faster
    // loop oscillates). c from the affine modulus overestimates the speed: a safe margin.
    const Real height = s.walls[1].y - s.walls[0].y;
    Real mass = 0;
    for (Real m : s.particles.mass) mass += m;
    const Real density = mass / (s.box.area() * height);
    const Real transit = height / std::sqrt(modulus / density);
    const Real period = period_steps * s.settings.dt;
    const Real slow = std::min<Real>(1, period / (2 * transit));
    servo.target_stress = p.stress;
    servo.compliance = height / modulus;
    servo.gain_p = p.boundary.period_servo.gain_p * slow;
    servo.gain_i = p.boundary.period_servo.gain_i * slow * slow;
    servo.max_speed = p.boundary.period_servo.max_speed;
    servo.restart_window(period_steps, mean);
    bottom.normal_law = std::move(servo);
  }
}

/// Mean of the last `count` values, and the least and greatest mean of their consecutive groups
/// of `group` values.
struct WindowStress {
  Real mean = 0, group_min = 0, group_max = 0;
};
WindowStress window_stress(const std::vector<Real>& v, std::size_t count, std::size_t group) {
  WindowStress w;
  const std::size_t first = v.size() - std::min(count, v.size());
  if (first == v.size() || group == 0) return w;
  Real sum = 0;
  for (std::size_t k = first; k < v.size(); ++k) sum += v[k];
  w.mean = sum / Real(v.size() - first);
  w.group_min = std::numeric_limits<Real>::infinity();
  w.group_max = -w.group_min;
  for (std::size_t g = first; g + group <= v.size(); g += group) {
    Real s = 0;
    for (std::size_t k = g; k < g + group; ++k) s += v[k];
    w.group_min = std::min(w.group_min, s / Real(group));
    w.group_max = std::max(w.group_max, s / Real(group));
  }
  if (w.group_min > w.group_max) w.group_min = w.group_max = w.mean;
  return w;
}

/// A record holding what the step was asked to do, before it is driven.
AcStepRecord planned_record(const AcStepParams& p) {
  AcStepRecord r;
  r.stress = p.stress;
  r.omega = p.omega;
  r.amplitude = p.amplitude;
  r.periods = p.periods;
  r.averaging_periods = p.averaging_periods;
  r.samples_per_period = p.samples_per_period;
  return r;
}

/// One drive of N periods from the stepper's state, measured over its last N' periods.
AcStepRecord drive_step(dem::Stepper& stepper, const AcStepParams& p, Real period_steps,
                        StageContext& ctx) {
  dem::DemState& s = stepper.state();
  const Real dt = s.settings.dt;
  AcStepRecord r = planned_record(p);
  const Real bottom_start = s.walls[0].y;
  set_bottom_law(s, p, p.boundary.kind, period_steps);
  s.walls[1].normal_law = dem::SineLaw{s.walls[1].y, p.amplitude, p.omega, s.time, 0.0};

  r.start_time = s.time;
  const ProbeTags tags = tag_probe(s, p.probe);
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    r.sample_mass += s.particles.mass[k];
    if (tags.layer[k]) {
      ++r.layer_beads;
      r.layer_mass += s.particles.mass[k];
    }
  }
  AcSampler sampler(p, tags, r, s.step, dt, ctx);
  stepper.run(sampler.steps(), ctx.stop, &sampler);
  // Leave the top wall at rest at its base position (the drive ends at a whole period).
  s.walls[1].normal_law = dem::FixedLaw{};
  r.periods = int(r.time.size() / std::size_t(p.samples_per_period));
  r.bottom_travel = s.walls[0].y - bottom_start;

  // <l_y> and the confinement over the averaging window (the last N' periods).
  const std::size_t spp = std::size_t(p.samples_per_period);
  const std::size_t averaged = std::size_t(p.averaging_periods) * spp;
  const std::size_t first = r.time.size() - std::min<std::size_t>(r.time.size(), averaged);
  Real sum = 0;
  for (std::size_t k = first; k < r.time.size(); ++k) sum += r.top_y[k] - r.bottom_y[k];
  r.mean_height = r.time.size() > first ? sum / Real(r.time.size() - first) : 0;
  r.drive_strain = r.mean_height > 0 ? p.amplitude / r.mean_height : 0;
  const WindowStress bottom = window_stress(r.bottom_stress, averaged, spp);
  const WindowStress top = window_stress(r.top_stress, averaged, spp);
  r.bottom_mean_stress = bottom.mean;
  r.bottom_period_min = bottom.group_min;
  r.bottom_period_max = bottom.group_max;
  r.top_mean_stress = top.mean;
  r.top_period_min = top.group_min;
  r.top_period_max = top.group_max;
  r.confined = std::abs(bottom.mean - p.stress) <= p.confinement_tolerance * p.stress;
  return r;
}

}  // namespace

AcStepRecord run_ac_step(dem::Stepper& stepper, const AcStepParams& p, StageContext& ctx) {
  dem::DemState& s = stepper.state();
  if (p.averaging_periods > p.periods || p.periods < 1 || p.samples_per_period < 2)
    throw InputError(msg("AC step: N = ", p.periods, ", N' = ", p.averaging_periods,
                         ", samples per period = ", p.samples_per_period,
                         ": expected N >= 1, N' <= N and at least 2 samples per period"));
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t first_step = s.step;
  const Real period_steps = 2 * std::numbers::pi / p.omega / s.settings.dt;
  if (!s.forces_valid) stepper.evaluate_forces();
  AcStepRecord r = planned_record(p);

  s.walls[1].normal_law = dem::FixedLaw{};
  if (p.boundary.kind == BottomBoundary::fixed && p.boundary.settle_periods > 0) {
    // Re-equilibration with the drive off, so that each step starts at the confining stress.
    set_bottom_law(s, p, BottomBoundary::period_servo, period_steps);
    stepper.run(std::llround(p.boundary.settle_periods * period_steps), ctx.stop);
    if (ctx.stop_requested()) return r;
  }
  for (int drive = 0;; ++drive) {
    r = drive_step(stepper, p, period_steps, ctx);
    r.drives = drive + 1;
    if (r.confined || drive >= p.boundary.repeat_unconfined || ctx.stop_requested()) break;
  }
  r.dem_steps = s.step - first_step;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

AcStepRecord run_ac_step(dem::DemState& state, const AcStepParams& params, StageContext& context) {
  dem::Stepper stepper(state, context.threads);
  return run_ac_step(stepper, params, context);
}

std::vector<AcStepRecord> run_sweep(
    dem::DemState& s, const AcStepParams& base, const std::vector<Real>& omegas, StageContext& ctx,
    const std::function<void(std::size_t, const AcStepRecord&)>& on_step) {
  std::vector<AcStepRecord> out;
  dem::Stepper stepper(s, ctx.threads);
  for (std::size_t k = 0; k < omegas.size() && !ctx.stop_requested(); ++k) {
    AcStepParams p = base;
    p.omega = omegas[k];
    out.push_back(run_ac_step(stepper, p, ctx));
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
