#include "pipeline/graph/stage_params.hpp"

#include <limits>

namespace gs::pipeline::params {

namespace {

Json material_to_json(const dem::Material& m) {
  return {{"youngs_modulus", m.youngs_modulus},
          {"poisson_ratio", m.poisson_ratio},
          {"density", m.density},
          {"friction", m.friction},
          {"rolling_friction", m.rolling_friction},
          {"restitution", m.restitution},
          {"air_damping", m.air_damping}};
}

dem::Material material_from_json(const Json& j) {
  dem::Material m;
  m.youngs_modulus = j.at("youngs_modulus");
  m.poisson_ratio = j.at("poisson_ratio");
  m.density = j.at("density");
  m.friction = j.at("friction");
  m.rolling_friction = j.at("rolling_friction");
  m.restitution = j.at("restitution");
  m.air_damping = j.at("air_damping");
  return m;
}

Json settings_to_json(const dem::StepSettings& s) {
  return {{"dt", s.dt},
          {"skin", s.skin},
          {"gravity", {s.gravity.x(), s.gravity.y(), s.gravity.z()}},
          {"overlap_limit", s.overlap_limit}};
}

dem::StepSettings settings_from_json(const Json& j) {
  dem::StepSettings s;
  s.dt = j.at("dt");
  s.skin = j.at("skin");
  const Json& g = j.at("gravity");
  s.gravity = Vec3(g.at(0).get<Real>(), g.at(1).get<Real>(), g.at(2).get<Real>());
  s.overlap_limit = j.at("overlap_limit");
  return s;
}

Json servo_to_json(const protocols::ServoSettings& s) {
  return {{"max_speed", s.max_speed}, {"gain_p", s.gain_p}, {"gain_i", s.gain_i}};
}

protocols::ServoSettings servo_from_json(const Json& j) {
  protocols::ServoSettings s;
  s.max_speed = j.at("max_speed");
  s.gain_p = j.at("gain_p");
  s.gain_i = j.at("gain_i");
  return s;
}

Json criterion_to_json(const protocols::EquilibriumCriterion& c) {
  return {{"enabled", c.enabled},
          {"stress_tolerance", c.stress_tolerance},
          {"kinetic_ratio", c.kinetic_ratio},
          {"height_tolerance", c.height_tolerance},
          {"window", c.window},
          {"check_interval", c.check_interval},
          {"consecutive", c.consecutive},
          {"min_duration", c.min_duration}};
}

protocols::EquilibriumCriterion criterion_from_json(const Json& j) {
  protocols::EquilibriumCriterion c;
  c.enabled = j.at("enabled");
  c.stress_tolerance = j.at("stress_tolerance");
  c.kinetic_ratio = j.at("kinetic_ratio");
  c.height_tolerance = j.at("height_tolerance");
  c.window = j.at("window");
  c.check_interval = j.at("check_interval");
  c.consecutive = j.at("consecutive");
  c.min_duration = j.at("min_duration");
  return c;
}

/// JSON has no infinity: an unbounded limit is stored as null.
Json bound_to_json(double x) {
  return std::isinf(x) ? Json() : Json(x);
}
double bound_from_json(const Json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

}  // namespace

Json packing_to_json(const protocols::PackingParams& p) {
  return {{"count", p.count},
          {"radius_small", p.radius_small},
          {"radius_large", p.radius_large},
          {"mass_fraction_small", p.mass_fraction_small},
          {"lx", p.lx},
          {"lz", p.lz},
          {"height", p.height},
          {"seed", p.seed},
          {"material", material_to_json(p.material)},
          {"settings", settings_to_json(p.settings)}};
}

protocols::PackingParams packing_from_json(const Json& j) {
  protocols::PackingParams p;
  p.count = j.at("count");
  p.radius_small = j.at("radius_small");
  p.radius_large = j.at("radius_large");
  p.mass_fraction_small = j.at("mass_fraction_small");
  p.lx = j.at("lx");
  p.lz = j.at("lz");
  p.height = j.at("height");
  p.seed = j.at("seed");
  p.material = material_from_json(j.at("material"));
  p.settings = settings_from_json(j.at("settings"));
  return p;
}

Json preparation_to_json(const Preparation& p) {
  return {{"compaction",
           {{"stress", p.compaction.stress},
            {"duration", p.compaction.duration},
            {"servo", servo_to_json(p.compaction.servo)},
            {"criterion", criterion_to_json(p.compaction.criterion)}}},
          {"perturbation",
           {{"stress", p.perturbation.stress},
            {"duration", p.perturbation.duration},
            {"omega", p.perturbation.omega},
            {"relative_amplitude", p.perturbation.relative_amplitude},
            {"servo", servo_to_json(p.perturbation.servo)},
            {"criterion", criterion_to_json(p.perturbation.criterion)}}},
          {"relaxation",
           {{"stress", p.relaxation.stress},
            {"duration", p.relaxation.duration},
            {"servo", servo_to_json(p.relaxation.servo)},
            {"criterion", criterion_to_json(p.relaxation.criterion)}}}};
}

Preparation preparation_from_json(const Json& j) {
  Preparation p;
  const Json& c = j.at("compaction");
  p.compaction.stress = c.at("stress");
  p.compaction.duration = c.at("duration");
  p.compaction.servo = servo_from_json(c.at("servo"));
  p.compaction.criterion = criterion_from_json(c.at("criterion"));
  const Json& t = j.at("perturbation");
  p.perturbation.stress = t.at("stress");
  p.perturbation.duration = t.at("duration");
  p.perturbation.omega = t.at("omega");
  p.perturbation.relative_amplitude = t.at("relative_amplitude");
  p.perturbation.servo = servo_from_json(t.at("servo"));
  p.perturbation.criterion = criterion_from_json(t.at("criterion"));
  const Json& r = j.at("relaxation");
  p.relaxation.stress = r.at("stress");
  p.relaxation.duration = r.at("duration");
  p.relaxation.servo = servo_from_json(r.at("servo"));
  p.relaxation.criterion = criterion_from_json(r.at("criterion"));
  return p;
}

Json cycle_to_json(const protocols::CycleParams& p) {
  return {{"paper_rate", p.paper_rate},       {"lid_speed", p.lid_speed},
          {"leg_time", p.leg_time},           {"strain_amplitude", p.strain_amplitude},
          {"transit_times", p.transit_times}, {"samples_per_leg", p.samples_per_leg},
          {"servo", servo_to_json(p.servo)}};
}

protocols::CycleParams cycle_from_json(const Json& j) {
  protocols::CycleParams p;
  p.paper_rate = j.at("paper_rate");
  p.lid_speed = j.at("lid_speed");
  p.leg_time = j.at("leg_time");
  p.strain_amplitude = j.at("strain_amplitude");
  p.transit_times = j.at("transit_times");
  p.samples_per_leg = j.at("samples_per_leg");
  p.servo = servo_from_json(j.at("servo"));
  return p;
}

Json refinement_to_json(const protocols::RefinementSettings& r) {
  return {{"enabled", r.enabled},
          {"rule", protocols::kRefinementRule},
          {"tolerance", r.tolerance},
          {"factor", r.factor},
          {"max_levels", r.max_levels},
          {"half_width", r.half_width},
          {"min_relative_prominence", r.min_relative_prominence},
          {"fit_level", r.fit_level},
          {"fit_half_window", r.fit_half_window},
          {"min_fit_points", r.min_fit_points}};
}

protocols::RefinementSettings refinement_from_json(const Json& j) {
  protocols::RefinementSettings r;
  r.enabled = j.at("enabled");
  r.tolerance = j.at("tolerance");
  r.factor = j.at("factor");
  r.max_levels = j.at("max_levels");
  r.half_width = j.at("half_width");
  r.min_relative_prominence = j.at("min_relative_prominence");
  r.fit_level = j.at("fit_level");
  r.fit_half_window = j.at("fit_half_window");
  r.min_fit_points = j.at("min_fit_points");
  return r;
}

namespace {

Json sweep_fixed_plan_json(const Sweep& s) {
  const protocols::AcStepParams& p = s.step;
  return {{"stress", p.stress},
          {"amplitude", p.amplitude},
          {"periods", p.periods},
          {"averaging_periods", p.averaging_periods},
          {"samples_per_period", p.samples_per_period},
          {"probe",
           {{"layer_bottom", p.probe.layer_bottom},
            {"layer_top", p.probe.layer_top},
            {"section_thickness", p.probe.section_thickness},
            {"slabs", p.probe.slabs}}},
          {"boundary",
           {{"kind", protocols::to_string(p.boundary.kind)},
            {"period_servo",
             {{"gain_p", p.boundary.period_servo.gain_p},
              {"gain_i", p.boundary.period_servo.gain_i},
              {"max_speed", p.boundary.period_servo.max_speed}}},
            {"reference_servo", servo_to_json(p.boundary.reference)},
            {"settle_periods", p.boundary.settle_periods},
            {"repeat_unconfined", p.boundary.repeat_unconfined}}},
          {"confinement_tolerance", p.confinement_tolerance},
          {"steady_state",
           {{"enabled", p.steady_state.enabled},
            {"window_periods", p.steady_state.window_periods},
            {"min_periods", p.steady_state.min_periods},
            {"tolerance", p.steady_state.tolerance}}},
          {"omegas", s.omegas},
          {"friction", s.friction},
          {"dt", s.dt},
          {"series", s.series == SeriesStorage::window ? "window" : "full"}};
}

}  // namespace

Json sweep_to_json(const Sweep& s) {
  Json j = sweep_fixed_plan_json(s);
  if (s.refinement.enabled) j["refinement"] = refinement_to_json(s.refinement);
  return j;
}

Sweep sweep_from_json(const Json& j) {
  Sweep s;
  protocols::AcStepParams& p = s.step;
  p.stress = j.at("stress");
  p.amplitude = j.at("amplitude");
  p.periods = j.at("periods");
  p.averaging_periods = j.at("averaging_periods");
  p.samples_per_period = j.at("samples_per_period");
  const Json& probe = j.at("probe");
  p.probe.layer_bottom = probe.at("layer_bottom");
  p.probe.layer_top = probe.at("layer_top");
  p.probe.section_thickness = probe.at("section_thickness");
  p.probe.slabs = probe.at("slabs");
  const Json& b = j.at("boundary");
  p.boundary.kind = protocols::bottom_boundary_from_string(b.at("kind"));
  const Json& ps = b.at("period_servo");
  p.boundary.period_servo.gain_p = ps.at("gain_p");
  p.boundary.period_servo.gain_i = ps.at("gain_i");
  p.boundary.period_servo.max_speed = ps.at("max_speed");
  p.boundary.reference = servo_from_json(b.at("reference_servo"));
  p.boundary.settle_periods = b.at("settle_periods");
  p.boundary.repeat_unconfined = b.at("repeat_unconfined");
  p.confinement_tolerance = j.at("confinement_tolerance");
  const Json& ss = j.at("steady_state");
  p.steady_state.enabled = ss.at("enabled");
  p.steady_state.window_periods = ss.at("window_periods");
  p.steady_state.min_periods = ss.at("min_periods");
  p.steady_state.tolerance = ss.at("tolerance");
  s.omegas = j.at("omegas").get<std::vector<Real>>();
  s.friction = j.at("friction");
  s.dt = j.at("dt");
  s.series = j.at("series") == "full" ? SeriesStorage::full : SeriesStorage::window;
  if (j.contains("refinement")) s.refinement = refinement_from_json(j.at("refinement"));
  return s;
}

Json peaks_to_json(const analysis::PeakOptions& p) {
  return {
      {"min_prominence", p.min_prominence}, {"min_relative_prominence", p.min_relative_prominence},
      {"fit_level", p.fit_level},           {"fit_half_window", p.fit_half_window},
      {"omega_min", p.omega_min},           {"omega_max", bound_to_json(p.omega_max)},
      {"power_spectrum", p.power_spectrum}};
}

analysis::PeakOptions peaks_from_json(const Json& j) {
  analysis::PeakOptions p;
  p.min_prominence = j.at("min_prominence");
  p.min_relative_prominence = j.at("min_relative_prominence");
  p.fit_level = j.at("fit_level");
  p.fit_half_window = j.at("fit_half_window");
  p.omega_min = j.at("omega_min");
  p.omega_max = bound_from_json(j.at("omega_max"));
  p.power_spectrum = j.at("power_spectrum");
  return p;
}

Json hertz_to_json(const analysis::HertzScalingOptions& h) {
  return {{"omega_exponent", h.omega_exponent},
          {"strain_exponent", h.strain_exponent},
          {"reference_stress", h.reference_stress},
          {"master_points", h.master_points},
          {"min_overlap_points", h.min_overlap_points}};
}

analysis::HertzScalingOptions hertz_from_json(const Json& j) {
  analysis::HertzScalingOptions h;
  h.omega_exponent = j.at("omega_exponent");
  h.strain_exponent = j.at("strain_exponent");
  h.reference_stress = j.at("reference_stress");
  h.master_points = j.at("master_points");
  h.min_overlap_points = j.at("min_overlap_points");
  return h;
}

Json softening_to_json(const analysis::SofteningOptions& s) {
  return {{"drop_fraction", s.drop_fraction},
          {"plateau_points", s.plateau_points},
          {"log_interpolation", s.log_interpolation}};
}

analysis::SofteningOptions softening_from_json(const Json& j) {
  analysis::SofteningOptions s;
  s.drop_fraction = j.at("drop_fraction");
  s.plateau_points = j.at("plateau_points");
  s.log_interpolation = j.at("log_interpolation");
  return s;
}

}  // namespace gs::pipeline::params
