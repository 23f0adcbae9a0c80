#include "pipeline/workflow/parse_workflow.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "dem/integrate/time_step_rule.hpp"
#include "io/material_json.hpp"
#include "io/sample_file.hpp"
#include "io/scene_json.hpp"
#include "pipeline/hash/sha256.hpp"

namespace gs::pipeline {

namespace {

using io::Json;
using io::JsonReader;

/// An array of numbers at `key`, each checked by `ok`; `fallback` when absent.
std::vector<Real> number_list(JsonReader& r, const std::string& key,
                              const std::vector<Real>& fallback, std::size_t min_size,
                              bool (*ok)(Real), const std::string& expected) {
  if (!r.has(key)) return fallback;
  const Json& v = r.raw(key);
  if (!v.is_array() || v.size() < min_size)
    r.fail(key, io::describe(v), msg("an array of at least ", min_size, " ", expected));
  std::vector<Real> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_number() || !ok(v[k].get<Real>()))
      r.fail(msg(key, "[", k, "]"), io::describe(v[k]), expected);
    out.push_back(v[k].get<Real>());
  }
  return out;
}

bool positive(Real x) {
  return std::isfinite(x) && x > 0;
}
bool non_negative(Real x) {
  return std::isfinite(x) && x >= 0;
}

void require_increasing(JsonReader& r, const std::string& key, const std::vector<Real>& v,
                        const std::string& what) {
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1]))
      r.fail(msg(key, "[", k, "]"), msg(v[k], " after ", v[k - 1]),
             msg(what, " in strictly increasing order (each value once)"));
}

/// A list of positive values, or {"from", "to", "count"} log-spaced.
std::vector<Real> positive_series(JsonReader& r, const std::string& key,
                                  const std::vector<Real>& fallback, const std::string& what,
                                  const std::string& reason) {
  if (!r.has(key)) return fallback;
  const Json& v = r.raw(key);
  std::vector<Real> out;
  if (v.is_object()) {
    JsonReader s(v, r.child_path(key));
    const Real from = s.number("from", 0), to = s.number("to", 0);
    if (!(from > 0))
      s.fail("from", io::describe(v.value("from", Json())), "a positive " + what + reason);
    if (!(to > from))
      s.fail("to", io::describe(v.value("to", Json())), msg("a value above from = ", from));
    const int count = int(s.required_integer("count", 2, 100000));
    s.finish();
    out = log_spaced(from, to, count);
  } else if (v.is_array()) {
    if (v.empty()) r.fail(key, io::describe(v), "at least one " + what);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<Real>()))
        r.fail(msg(key, "[", k, "]"), io::describe(v[k]), "a finite number");
      if (!(v[k].get<Real>() > 0))
        r.fail(msg(key, "[", k, "]"), io::describe(v[k]), "a positive " + what + reason);
      out.push_back(v[k].get<Real>());
    }
    require_increasing(r, key, out, what + "s");
  } else {
    r.fail(key, io::describe(v),
           "an array of " + what + "s or an object {\"from\", \"to\", \"count\"} (log-spaced)");
  }
  return out;
}

void parse_integration(JsonReader& r, dem::StepSettings& s) {
  s.dt = r.positive_number("dt", s.dt);
  s.skin = r.positive_number("skin", s.skin);
  s.overlap_limit = r.number("overlap_limit", s.overlap_limit, 0.0, 1.0);
  if (!(s.overlap_limit > 0)) r.fail("overlap_limit", msg(s.overlap_limit), "a fraction in (0, 1]");
  r.finish();
}

void parse_servo(JsonReader& parent, const std::string& key, protocols::ServoSettings& s) {
  auto r = parent.object(key);
  if (!r) return;
  s.max_speed = r->positive_number("max_speed", s.max_speed);
  s.gain_p = r->positive_number("gain_p", s.gain_p);
  s.gain_i = r->number("gain_i", s.gain_i, 0.0);
  r->finish();
}

void parse_criterion(JsonReader& parent, protocols::EquilibriumCriterion& c) {
  auto r = parent.object("criterion");
  if (!r) return;
  c.enabled = r->boolean("enabled", c.enabled);
  c.stress_tolerance = r->positive_number("stress_tolerance", c.stress_tolerance);
  c.kinetic_ratio = r->positive_number("kinetic_ratio", c.kinetic_ratio);
  c.height_tolerance = r->positive_number("height_tolerance", c.height_tolerance);
  c.window = r->positive_number("window", c.window);
  c.check_interval = r->positive_number("check_interval", c.check_interval);
  c.consecutive = int(r->integer("consecutive", c.consecutive, 1, 1000000));
  c.min_duration = r->number("min_duration", c.min_duration, 0.0);
  r->finish();
}

/// The sample a checkpoint file holds, as `packing` describes a generated one: what the
/// workflow's checks and cost estimates need to see.
void describe_checkpoint_sample(JsonReader& r, SampleSpec& s) {
  for (const char* key :
       {"seeds", "count", "radius_small", "radius_large", "mass_fraction_small", "box"})
    if (r.has(key))
      r.fail(key, io::describe(r.raw(key)),
             "no value: the sample file named by checkpoint fixes the beads and the box");
  const std::string path = r.string("checkpoint", "");
  if (!std::filesystem::is_regular_file(path))
    r.fail("checkpoint", '"' + path + '"', "a readable checkpoint (HDF5) or scene (.json) file");
  const dem::DemState state = io::read_sample_file(path);
  if (state.particles.size() == 0) r.fail("checkpoint", '"' + path + '"', "a sample with beads");
  protocols::PackingParams& p = s.packing;
  const auto [small, large] =
      std::minmax_element(state.particles.radius.begin(), state.particles.radius.end());
  p.count = std::int64_t(state.particles.size());
  p.radius_small = *small;
  p.radius_large = *large;
  p.lx = state.box.lx();
  p.lz = state.box.lz();
  p.height = state.walls[1].y - state.walls[0].y;
  p.material = state.material;
  p.settings = state.settings;
  s.seeds = {0};
  s.checkpoint = path;
  s.checkpoint_sha256 = sha256_file_hex(path);
  if (!r.has("stresses"))
    r.fail("stresses", "nothing",
           "the one confining stress the sample file was prepared at, e.g. [1e5] (Pa)");
  s.stresses = positive_series(r, "stresses", {}, "stress (Pa)",
                               ": a confining stress is compressive, sigma > 0");
  if (s.stresses.size() != 1)
    r.fail("stresses", msg(s.stresses.size(), " values"),
           "one stress: a sample file holds one prepared sample");
  r.finish();
}

/// The list at "seeds": distinct non-negative integers, each one of `allowed` when given (a sweep
/// group's seeds must name prepared packings).
std::vector<std::uint64_t> seed_list(JsonReader& r, const std::vector<std::uint64_t>* allowed) {
  const Json& v = r.raw("seeds");
  if (!v.is_array() || v.empty())
    r.fail(
        "seeds", io::describe(v),
        allowed ? "a non-empty array of seeds from samples.seeds" : "a non-empty array of seeds");
  std::vector<std::uint64_t> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const bool integer = v[k].is_number_integer() && v[k].get<std::int64_t>() >= 0;
    if (!integer || (allowed && std::find(allowed->begin(), allowed->end(),
                                          v[k].get<std::uint64_t>()) == allowed->end()))
      r.fail(msg("seeds[", k, "]"), io::describe(v[k]),
             allowed ? "one of samples.seeds (a sweep runs on a prepared sample)"
                     : "a non-negative integer");
    const auto seed = v[k].get<std::uint64_t>();
    if (std::find(out.begin(), out.end(), seed) != out.end())
      r.fail(msg("seeds[", k, "]"), io::describe(v[k]), "each seed once");
    out.push_back(seed);
  }
  return out;
}

void parse_samples(JsonReader& r, SampleSpec& s) {
  if (r.has("checkpoint")) return describe_checkpoint_sample(r, s);
  protocols::PackingParams& p = s.packing;
  if (r.has("seeds")) s.seeds = seed_list(r, nullptr);
  p.count = r.integer("count", p.count, 1, 10000000);
  const std::string radius_reason = " (a radius is a length: it must be positive)";
  for (const char* key : {"radius_small", "radius_large"}) {
    if (!r.has(key)) continue;
    const Json& v = r.raw(key);
    if (!v.is_number() || !(v.get<Real>() > 0) || !std::isfinite(v.get<Real>()))
      r.fail(key, io::describe(v), "a positive finite number in m" + radius_reason);
    (std::string(key) == "radius_small" ? p.radius_small : p.radius_large) = v.get<Real>();
  }
  p.mass_fraction_small = r.number("mass_fraction_small", p.mass_fraction_small, 0.0, 1.0);
  if (auto box = r.object("box")) {
    p.lx = box->positive_number("lx", p.lx);
    p.lz = box->positive_number("lz", p.lz);
    p.height = box->positive_number("height", p.height);
    box->finish();
  }
  const Real range = 2 * std::max(p.radius_small, p.radius_large) + p.settings.skin;
  if (!(range < 0.5 * std::min(p.lx, p.lz)))
    r.fail("box", msg("lx = ", p.lx, " m, lz = ", p.lz, " m"),
           msg("periodic lengths above twice the interaction range 2 r_max + skin = ", range,
               " m (the minimum image convention needs it)"));
  if (!(p.height > 2 * std::max(p.radius_small, p.radius_large)))
    r.fail("box.height", msg(p.height, " m"),
           msg("a wall gap above one large bead diameter (", 2 * p.radius_large, " m)"));
  s.stresses = positive_series(r, "stresses", log_spaced(1e4, 1.438e6, 10), "stress (Pa)",
                               ": a confining stress is compressive, sigma > 0");
  r.finish();
}

void parse_preparation(JsonReader& r, PreparationSpec& p) {
  if (auto c = r.object("compaction")) {
    p.compaction.duration = c->positive_number("duration", p.compaction.duration);
    parse_servo(*c, "servo", p.compaction.servo);
    parse_criterion(*c, p.compaction.criterion);
    c->finish();
  }
  if (auto c = r.object("perturbation")) {
    p.perturbation.duration = c->number("duration", p.perturbation.duration, 0.0);
    p.perturbation.omega = c->positive_number("omega", p.perturbation.omega);
    p.perturbation.relative_amplitude =
        c->number("relative_amplitude", p.perturbation.relative_amplitude, 0.0, 0.1);
    parse_servo(*c, "servo", p.perturbation.servo);
    parse_criterion(*c, p.perturbation.criterion);
    c->finish();
  }
  if (auto c = r.object("relaxation")) {
    p.relaxation.duration = c->number("duration", p.relaxation.duration, 0.0);
    parse_servo(*c, "servo", p.relaxation.servo);
    parse_criterion(*c, p.relaxation.criterion);
    c->finish();
  }
  if (auto c = r.object("checkpoint")) {
    p.checkpoint_simulated_time = c->positive_number("simulated_time", p.checkpoint_simulated_time);
    p.checkpoint_wall_time = c->positive_number("wall_time", p.checkpoint_wall_time);
    c->finish();
  }
  r.finish();
}

void parse_cycles(JsonReader& r, CycleSpec& c) {
  c.enabled = r.boolean("enabled", c.enabled);
  protocols::CycleParams& p = c.params;
  p.paper_rate = r.boolean("paper_rate", p.paper_rate);
  p.lid_speed = r.positive_number("lid_speed", p.lid_speed);
  p.leg_time = r.positive_number("leg_time", p.leg_time);
  p.strain_amplitude = r.positive_number("strain_amplitude", p.strain_amplitude);
  p.transit_times = r.positive_number("transit_times", p.transit_times);
  p.samples_per_leg = int(r.integer("samples_per_leg", p.samples_per_leg, 3, 1000000));
  r.finish();
}

std::vector<Real> parse_frequencies(JsonReader& parent) {
  if (!parent.has("frequencies"))
    return protocols::linear_frequency_plan(6.2e3, 6.2e5, 1.9e2);  // the paper's plan
  const Json& v = parent.raw("frequencies");
  const std::string path = parent.child_path("frequencies");
  if (v.is_array()) {
    // The reader refers to `wrapped`, which must outlive it.
    const Json wrapped = {{"frequencies", v}};
    JsonReader wrap(wrapped, parent.path());
    std::vector<Real> out =
        number_list(wrap, "frequencies", {}, 1, positive, "a positive angular frequency in rad/s");
    require_increasing(wrap, "frequencies", out, "angular frequencies");
    return out;
  }
  if (!v.is_object())
    parent.fail("frequencies", io::describe(v),
                "an array of angular frequencies (rad/s) or an object {\"from\", \"to\", "
                "\"step\"} or {\"from\", \"to\", \"count\", \"spacing\"}");
  JsonReader f(v, path);
  const Real from = f.positive_number("from", std::nullopt);
  const Real to = f.positive_number("to", std::nullopt);
  if (!(to >= from)) f.fail("to", msg(to), msg("a value at or above from = ", from));
  std::vector<Real> out;
  if (f.has("step")) {
    if (f.has("count")) f.fail("count", "both step and count", "one of them");
    const Real step = f.positive_number("step", std::nullopt);
    if ((to - from) / step > 1e7)
      f.fail("step", msg(step), msg("at most 1e7 frequencies between ", from, " and ", to));
    out = protocols::linear_frequency_plan(from, to, step);
  } else {
    const int count = int(f.required_integer("count", 1, 10000000));
    const std::string spacing = f.choice("spacing", {"linear", "log"}, "linear");
    if (count == 1) {
      out = {from};
    } else if (spacing == "log") {
      out = log_spaced(from, to, count);
    } else {
      for (int k = 0; k < count; ++k)
        out.push_back(k + 1 == count ? to : from + (to - from) * Real(k) / Real(count - 1));
    }
    if (count > 1 && !(to > from)) f.fail("to", msg(to), msg("a value above from = ", from));
  }
  f.finish();
  return out;
}

SweepSpec parse_sweep(JsonReader& r, const SampleSpec& samples, const dem::Material& material,
                      const dem::StepSettings& settings, int index) {
  SweepSpec s;
  s.name = r.string("name", msg("sweep", index));
  if (s.name.empty() || s.name.size() > 40 ||
      !std::all_of(s.name.begin(), s.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
      }))
    r.fail("name", '"' + s.name + '"', "1 to 40 letters, digits, '_' or '-'");
  if (!r.has("stresses") || (r.raw("stresses").is_string() && r.raw("stresses") == "all")) {
    s.stresses = samples.stresses;
  } else {
    s.stresses = positive_series(r, "stresses", {}, "stress (Pa)",
                                 ": a confining stress is compressive, sigma > 0");
    for (std::size_t k = 0; k < s.stresses.size(); ++k)
      if (std::find(samples.stresses.begin(), samples.stresses.end(), s.stresses[k]) ==
          samples.stresses.end())
        r.fail(msg("stresses[", k, "]"), msg(s.stresses[k]),
               "one of samples.stresses (a sweep runs on a prepared sample)");
  }
  s.seeds = r.has("seeds") ? seed_list(r, &samples.seeds) : samples.seeds;
  if (!r.has("amplitudes")) r.fail("amplitudes", "nothing", "an array of drive amplitudes in m");
  s.amplitudes =
      positive_series(r, "amplitudes", {}, "drive amplitude (m)", ": an amplitude is a length");
  s.omegas = parse_frequencies(r);
  protocols::AcStepParams& p = s.step;
  p.periods = int(r.integer("periods", p.periods, 1, 100000000));
  p.averaging_periods = int(r.integer("averaging_periods", p.averaging_periods, 1, 100000000));
  if (p.averaging_periods > p.periods)
    r.fail("averaging_periods", msg(p.averaging_periods),
           msg("N' <= N = ", p.periods,
               " (the averaging window is the last N' of the N periods driven)"));
  p.samples_per_period = int(r.integer("samples_per_period", p.samples_per_period, 4, 100000));
  if (r.has("dt")) s.dt = r.number("dt", 0.0, 1e-10, 1e-5);
  const Real dt = s.dt > 0 ? s.dt : settings.dt;
  const Real highest = s.omegas.back();
  const Real sample_interval = 2 * std::numbers::pi / highest / p.samples_per_period;
  if (sample_interval < dt)
    r.fail("samples_per_period", msg(p.samples_per_period),
           msg("at most ", std::floor(2 * std::numbers::pi / highest / dt),
               " at the highest frequency ", highest,
               " rad/s: a sample interval must be at least "
               "one time step dt = ",
               dt, " s"));
  s.friction = number_list(r, "friction", {material.friction}, 1, non_negative,
                           "a friction coefficient mu_s >= 0");
  require_increasing(r, "friction", s.friction, "friction coefficients");
  if (auto probe = r.object("probe")) {
    protocols::ProbeLayout& l = p.probe;
    l.layer_bottom = probe->number("layer_bottom", l.layer_bottom, 0.0, 1.0);
    l.layer_top = probe->number("layer_top", l.layer_top, 0.0, 1.0);
    if (!(l.layer_top > l.layer_bottom))
      probe->fail("layer_top", msg(l.layer_top),
                  msg("a fraction of l_y above layer_bottom = ", l.layer_bottom));
    l.section_thickness = probe->positive_number("section_thickness", l.section_thickness);
    l.slabs = int(probe->integer("slabs", l.slabs, 1, 10000));
    probe->finish();
  }
  if (r.has("servo"))
    r.fail("servo", "a servo",
           "boundary.reference_servo (the bottom wall is now a choice: see "
           "boundary.kind in docs/workflow-format.md)");
  if (auto b = r.object("boundary")) {
    protocols::BoundarySettings& bs = p.boundary;
    bs.kind = protocols::bottom_boundary_from_string(
        b->choice("kind", {"period_servo", "reference_servo", "fixed"}, to_string(bs.kind)));
    if (auto ps = b->object("period_servo")) {
      bs.period_servo.gain_p = ps->number("gain_p", bs.period_servo.gain_p, 1e-6, 2.0);
      bs.period_servo.gain_i = ps->number("gain_i", bs.period_servo.gain_i, 0.0, 1.0);
      bs.period_servo.max_speed = ps->positive_number("max_speed", bs.period_servo.max_speed);
      ps->finish();
    }
    parse_servo(*b, "reference_servo", bs.reference);
    bs.settle_periods = int(b->integer("settle_periods", bs.settle_periods, 0, 100000000));
    bs.repeat_unconfined = int(b->integer("repeat_unconfined", bs.repeat_unconfined, 0, 100));
    b->finish();
  }
  p.confinement_tolerance = r.number("confinement_tolerance", p.confinement_tolerance, 1e-6, 1.0);
  if (auto ss = r.object("steady_state")) {
    protocols::SteadyStateEnd& e = p.steady_state;
    e.enabled = ss->boolean("enabled", true);
    e.window_periods = int(ss->integer("window_periods", e.window_periods, 2, 100000));
    e.min_periods = int(ss->integer("min_periods", e.min_periods, 0, 100000000));
    e.tolerance = ss->number("tolerance", e.tolerance, 1e-6, 1.0);
    ss->finish();
  }
  if (auto rf = r.object("refinement")) {
    protocols::RefinementSettings& f = s.refinement;
    f.enabled = rf->boolean("enabled", true);
    f.tolerance = rf->number("tolerance", f.tolerance, 1e-6, 0.5);
    f.factor = int(rf->integer("factor", f.factor, 2, 1000));
    f.max_levels = int(rf->integer("max_levels", f.max_levels, 1, 10));
    f.half_width = int(rf->integer("half_width", f.half_width, 1, 1000));
    f.min_relative_prominence =
        rf->number("min_relative_prominence", f.min_relative_prominence, 0.0, 1.0);
    f.fit_level = rf->number("fit_level", f.fit_level, 0.0, 1.0);
    f.fit_half_window = int(rf->integer("fit_half_window", f.fit_half_window, 2, 100000));
    f.min_fit_points = int(rf->integer("min_fit_points", f.min_fit_points, 5, 100000));
    f.onset = rf->boolean("onset", f.onset);
    rf->finish();
    if (f.enabled && s.omegas.size() < 5)
      r.fail("frequencies", msg(s.omegas.size(), " frequencies"),
             "at least 5 for a refined plan (its coarse grid must show a peak's top)");
  }
  s.series = r.choice("series", {"window", "full"}, "window") == "full" ? SeriesStorage::full
                                                                        : SeriesStorage::window;
  s.checkpoint_every = int(r.integer("checkpoint_every", s.checkpoint_every, 1, 100000000));
  r.finish();
  return s;
}

StrainAxisChoice parse_axis(JsonReader& r, StrainAxisChoice fallback) {
  const std::string name =
      r.choice("axis", {"local_strain", "drive_strain"},
               fallback == StrainAxisChoice::local_strain ? "local_strain" : "drive_strain");
  return name == "local_strain" ? StrainAxisChoice::local_strain : StrainAxisChoice::drive_strain;
}

void parse_analysis(JsonReader& r, AnalysisSpec& a) {
  if (auto s = r.object("local_strain")) {
    a.harmonics = int(s->integer("harmonics", a.harmonics, 1, 20));
    a.edge = s->choice("edge", {"trim", "linear_extrapolate"}, "trim") == "trim"
                 ? analysis::EdgeMode::Trim
                 : analysis::EdgeMode::LinearExtrapolate;
    s->finish();
  }
  if (auto s = r.object("peaks")) {
    analysis::PeakOptions& p = a.peaks;
    p.min_prominence = s->number("min_prominence", p.min_prominence, 0.0);
    p.min_relative_prominence =
        s->number("min_relative_prominence", p.min_relative_prominence, 0.0, 1.0);
    p.fit_level = s->number("fit_level", p.fit_level, 0.0, 1.0);
    p.fit_half_window = std::size_t(s->integer("fit_half_window", p.fit_half_window, 2, 100000));
    p.omega_min = s->number("omega_min", p.omega_min, 0.0);
    p.omega_max = s->positive_number("omega_max", p.omega_max);
    if (!(p.omega_max > p.omega_min))
      s->fail("omega_max", msg(p.omega_max), msg("a value above omega_min = ", p.omega_min));
    p.power_spectrum = s->boolean("power_spectrum", p.power_spectrum);
    a.include_unconfined = s->boolean("include_unconfined", a.include_unconfined);
    s->finish();
  }
  if (auto s = r.object("tracking")) {
    a.tracking.max_relative_shift =
        s->positive_number("max_relative_shift", a.tracking.max_relative_shift);
    s->finish();
  }
  if (auto s = r.object("softening")) {
    a.softening.drop_fraction = s->number("drop_fraction", a.softening.drop_fraction, 0.0, 1.0);
    if (!(a.softening.drop_fraction > 0 && a.softening.drop_fraction < 1))
      s->fail("drop_fraction", msg(a.softening.drop_fraction), "a fraction in (0, 1)");
    a.softening.plateau_points =
        std::size_t(s->integer("plateau_points", a.softening.plateau_points, 1, 1000));
    a.softening.log_interpolation = s->boolean("log_interpolation", a.softening.log_interpolation);
    a.softening_axis = parse_axis(*s, a.softening_axis);
    s->finish();
  }
  if (auto s = r.object("hertz")) {
    analysis::HertzScalingOptions& h = a.hertz;
    h.omega_exponent = s->number("omega_exponent", h.omega_exponent, -10.0, 10.0);
    h.strain_exponent = s->number("strain_exponent", h.strain_exponent, -10.0, 10.0);
    h.reference_stress = s->positive_number("reference_stress", h.reference_stress);
    h.master_points = std::size_t(s->integer("master_points", h.master_points, 2, 100000));
    h.min_overlap_points =
        std::size_t(s->integer("min_overlap_points", h.min_overlap_points, 1, 100000));
    a.hertz_mode = int(s->integer("mode", a.hertz_mode, 0, 1000));
    a.hertz_axis = parse_axis(*s, a.hertz_axis);
    s->finish();
  }
  if (auto s = r.object("moduli")) {
    a.moduli_relation = s->choice("relation", {"paper_as_written", "uniaxial_strain"},
                                  "uniaxial_strain") == "paper_as_written"
                            ? analysis::CompressionRelation::PaperAsWritten
                            : analysis::CompressionRelation::UniaxialStrain;
    a.shear_relation = s->choice("shear_relation", {"engineering_strain", "paper_as_written"},
                                 "engineering_strain") == "paper_as_written"
                           ? analysis::ShearRelation::PaperAsWritten
                           : analysis::ShearRelation::EngineeringStrain;
    a.power_law_confidence = s->number("confidence", a.power_law_confidence, 0.0, 1.0);
    if (!(a.power_law_confidence > 0 && a.power_law_confidence < 1))
      s->fail("confidence", msg(a.power_law_confidence), "a level in (0, 1)");
    s->finish();
  }
  r.finish();
}

dem::TimeStepRule samples_time_step_rule(const protocols::PackingParams& p) {
  return dem::time_step_rule(p.material, std::min(p.radius_small, p.radius_large),
                             p.settings.overlap_limit);
}

}  // namespace

std::string time_step_warning(const Workflow& w) {
  const protocols::PackingParams& p = w.samples.packing;
  return dem::time_step_warning(p.settings.dt, samples_time_step_rule(p));
}

std::vector<Real> log_spaced(Real from, Real to, int count) {
  GS_ASSERT(count >= 2 && from > 0 && to > from);
  std::vector<Real> out(count);
  const Real ratio = std::log(to / from);
  for (int k = 0; k < count; ++k)
    out[k] = k == 0 ? from : k + 1 == count ? to : from * std::exp(ratio * Real(k) / (count - 1));
  return out;
}

Workflow parse_workflow(const io::Json& document, const std::string& fallback_name) {
  JsonReader root(document, "");
  Workflow w;
  w.name = root.string("name", fallback_name);
  if (w.name.empty()) root.fail("name", "\"\"", "a non-empty campaign name");
  w.description = root.string("description", "");
  // Material and integration first: the sample and sweep checks depend on them.
  if (auto m = root.object("material")) io::parse_material(*m, w.samples.packing.material);
  if (auto m = root.object("integration")) parse_integration(*m, w.samples.packing.settings);
  {
    auto s = root.object("samples");
    if (s)
      parse_samples(*s, w.samples);
    else
      w.samples.stresses = log_spaced(1e4, 1.438e6, 10);
  }
  {
    const protocols::PackingParams& p = w.samples.packing;
    const dem::TimeStepRule rule = samples_time_step_rule(p);
    if (p.settings.dt > rule.refused())
      throw InputError(msg("integration.dt: found ", dem::seconds_text(p.settings.dt),
                           ", expected ", dem::time_step_limit_text(rule)));
  }
  if (!w.samples.checkpoint.empty())
    for (const char* key : {"material", "integration", "preparation"})
      if (root.has(key))
        root.fail(key, io::describe(root.raw(key)),
                  "no value: samples.checkpoint names a prepared sample, which fixes it");
  if (auto p = root.object("preparation")) parse_preparation(*p, w.preparation);
  if (auto c = root.object("cycles")) parse_cycles(*c, w.cycles);
  w.analysis.peaks.omega_max = 2.5e5;  // paper: resonances below 2.5e5 rad/s
  if (auto a = root.object("analysis")) parse_analysis(*a, w.analysis);
  if (root.has("sweeps")) {
    const Json& list = root.array("sweeps");
    std::set<std::string> names;
    for (std::size_t k = 0; k < list.size(); ++k) {
      JsonReader r(list[k], msg("sweeps[", k, "]"));
      SweepSpec s =
          parse_sweep(r, w.samples, w.samples.packing.material, w.samples.packing.settings, int(k));
      if (!names.insert(s.name).second)
        r.fail("name", '"' + s.name + '"', "a name no other sweep uses");
      if (s.step.samples_per_period <= 2 * w.analysis.harmonics)
        r.fail("samples_per_period", msg(s.step.samples_per_period),
               msg("more than 2 x analysis.local_strain.harmonics = ", 2 * w.analysis.harmonics,
                   " (Nyquist)"));
      w.sweeps.push_back(std::move(s));
    }
  }
  if (auto o = root.object("outputs")) {
    if (auto s = o->object("snapshots")) {
      w.outputs.snapshot_sweep_end = s->boolean("sweep_end", w.outputs.snapshot_sweep_end);
      s->finish();
    }
    o->finish();
  }
  root.finish();
  return w;
}

io::Json read_workflow_json(const std::string& file) {
  return io::read_json_file(file);
}

Workflow load_workflow(const std::string& file) {
  const io::Json doc = read_workflow_json(file);
  try {
    return parse_workflow(doc, std::filesystem::path(file).stem().string());
  } catch (const InputError& e) {
    throw InputError(msg(file, ": ", e.what()));
  }
}

}  // namespace gs::pipeline
