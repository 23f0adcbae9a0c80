#include "pipeline/stages/analysis_stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "analysis/columns.hpp"
#include "analysis/hertz_scaling.hpp"
#include "analysis/json.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/moduli.hpp"
#include "analysis/peaks.hpp"
#include "analysis/power_law.hpp"
#include "analysis/softening.hpp"
#include "analysis/spectrum.hpp"
#include "core/error.hpp"
#include "pipeline/graph/stage_params.hpp"
#include "pipeline/stages/mode_shapes.hpp"
#include "pipeline/stages/resonance_modulus.hpp"
#include "pipeline/stages/state_files.hpp"
#include "pipeline/stages/sweep_records.hpp"

namespace gs::pipeline {

using Json = nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Artifact> inputs_of(const Campaign& c, const NodeSpec& node, const StageEnv& env) {
  std::vector<Artifact> out;
  for (std::size_t in : node.inputs) out.push_back(load_entry_artifact(env.store, c.nodes[in].key));
  return out;
}

double mean_of_last(const std::vector<Real>& v, std::size_t count) {
  const std::size_t first = v.size() - std::min(count, v.size());
  double sum = 0;
  for (std::size_t k = first; k < v.size(); ++k) sum += v[k];
  return v.size() > first ? sum / double(v.size() - first) : kNaN;
}

Artifact unavailable(Json meta, const std::string& reason) {
  Artifact a;
  a.summary = std::move(meta);
  a.summary["available"] = false;
  a.summary["reason"] = reason;
  return a;
}

// --- moduli ---------------------------------------------------------------------------------

Artifact moduli(const NodeSpec& node, const std::vector<Artifact>& in) {
  const auto relation = node.params.at("relation") == "paper_as_written"
                            ? analysis::CompressionRelation::PaperAsWritten
                            : analysis::CompressionRelation::UniaxialStrain;
  const auto shear_relation = node.params.at("shear_relation") == "paper_as_written"
                                  ? analysis::ShearRelation::PaperAsWritten
                                  : analysis::ShearRelation::EngineeringStrain;
  const auto other_shear_relation = shear_relation == analysis::ShearRelation::PaperAsWritten
                                        ? analysis::ShearRelation::EngineeringStrain
                                        : analysis::ShearRelation::PaperAsWritten;
  const ColumnTable& comp = in.at(0).table("cycle");
  const ColumnTable& shear = in.at(1).table("cycle");
  // The compression cycle records eps_yy < 0 under a compressive (positive) sigma_yy; the fit
  // needs one sign convention, so the strain is taken positive in compression.
  std::vector<double> comp_strain = comp.column("strain");
  for (double& e : comp_strain) e = -e;
  const Json meta = {{"stress", in.at(0).summary.at("stress")}};
  try {
    const analysis::StressStrainCycle c{comp_strain, comp.column("stress")};
    const analysis::StressStrainCycle sh{shear.column("strain"), shear.column("stress")};
    const analysis::ElasticModuli m = analysis::elastic_moduli(c, sh, relation, shear_relation);
    Artifact a;
    a.summary = meta;
    a.summary["available"] = true;
    a.summary["moduli"] = m;
    a.add_table("moduli", analysis::to_table(m));
    // Both readings of eq. (7) are reported; the other one may be unphysical (nu out of range).
    try {
      const analysis::ElasticModuli other =
          analysis::elastic_moduli(c, sh, relation, other_shear_relation);
      a.summary["other_shear_reading"] = other;
      a.add_table("moduli_other_shear_reading", analysis::to_table(other));
    } catch (const InputError& e) {
      a.summary["other_shear_reading"] = {{"available", false}, {"reason", e.what()}};
    }
    return a;
  } catch (const InputError& e) {
    return unavailable(meta, e.what());
  }
}

Artifact moduli_vs_stress(const NodeSpec& node, const std::vector<Artifact>& in) {
  std::vector<double> stress, bulk, shear, young, poisson, bulk_other, shear_other;
  Json notes = Json::array();
  for (const Artifact& m : in) {
    if (!m.summary.value("available", false)) {
      notes.push_back(msg("sigma = ", m.summary.at("stress").get<double>(),
                          " Pa: ", m.summary.value("reason", "")));
      continue;
    }
    const ColumnTable& t = m.table("moduli");
    stress.push_back(m.summary.at("stress"));
    bulk.push_back(t.column("bulk").at(0));
    shear.push_back(t.column("shear_modulus").at(0));
    young.push_back(t.column("young").at(0));
    poisson.push_back(t.column("poisson").at(0));
    const bool other = m.has_table("moduli_other_shear_reading");
    bulk_other.push_back(other ? m.table("moduli_other_shear_reading").column("bulk").at(0) : kNaN);
    shear_other.push_back(
        other ? m.table("moduli_other_shear_reading").column("shear_modulus").at(0) : kNaN);
  }
  Artifact a;
  a.add_table("moduli", {{"stress", "bulk", "shear_modulus", "young", "poisson",
                          "bulk_other_shear_reading", "shear_modulus_other_shear_reading"},
                         {"Pa", "Pa", "Pa", "Pa", "", "Pa", "Pa"},
                         {stress, bulk, shear, young, poisson, bulk_other, shear_other}});
  const double confidence = node.params.at("confidence");
  for (const auto& [name, values] :
       {std::pair{"bulk", &bulk}, std::pair{"shear_modulus", &shear}}) {
    try {
      const analysis::PowerLawFit f = analysis::fit_power_law(stress, *values, confidence);
      a.summary["power_law"][name] = f;
      a.add_table(std::string("power_law_") + name, analysis::to_table(f));
    } catch (const InputError& e) {
      a.summary["power_law"][name] = {{"available", false}, {"reason", e.what()}};
    }
  }
  a.summary["notes"] = notes;
  return a;
}

// --- sweep analysis -------------------------------------------------------------------------

/// The per-step confinement columns the spectrum table carries beside the analysis results
/// (AcStepRecord: the drive-period stresses and the bottom wall's travel).
struct Confinement {
  const char* name;
  const char* unit;
  double (*get)(const protocols::AcStepRecord&);
};
const Confinement kConfinement[] = {
    {"confined", "", [](const protocols::AcStepRecord& r) { return r.confined ? 1.0 : 0.0; }},
    {"bottom_mean_stress", "Pa",
     [](const protocols::AcStepRecord& r) { return double(r.bottom_mean_stress); }},
    {"top_mean_stress", "Pa",
     [](const protocols::AcStepRecord& r) { return double(r.top_mean_stress); }},
    {"bottom_period_min", "Pa",
     [](const protocols::AcStepRecord& r) { return double(r.bottom_period_min); }},
    {"bottom_period_max", "Pa",
     [](const protocols::AcStepRecord& r) { return double(r.bottom_period_max); }},
    {"bottom_travel", "m",
     [](const protocols::AcStepRecord& r) { return double(r.bottom_travel); }},
    {"drives", "", [](const protocols::AcStepRecord& r) { return double(r.drives); }},
};

Artifact spectrum(const NodeSpec& node, const std::vector<Artifact>& in) {
  const Artifact& sweep = in.at(0);
  analysis::OscillationOptions opt;
  opt.harmonics = node.params.at("harmonics");
  opt.edge = node.params.at("edge") == "trim" ? analysis::EdgeMode::Trim
                                              : analysis::EdgeMode::LinearExtrapolate;
  std::vector<analysis::SweepPoint> points;
  std::vector<std::vector<double>> confinement(std::size(kConfinement));
  // The 2 omega and 3 omega amplitudes of eps_local (the paper's harmonics), from a fit with at
  // least three harmonics; NaN where the sampling cannot resolve 3 omega.
  std::vector<double> second, third;
  Json fits = Json::array();
  double layer_mass = 0, sample_mass = 0, strain_sum = 0;
  std::int64_t unconfined = 0;
  const std::size_t steps = sweep_step_count(sweep);
  for (std::size_t k = 0; k < steps; ++k) {
    const protocols::AcStepRecord r = sweep_step(sweep, k);
    if (k > 0 && !(r.omega > points.back().omega))
      throw InputError(msg("spectrum: step ", k, " of the sweep is at omega = ", r.omega,
                           " rad/s, not above the step before it"));
    opt.samples_per_period = std::size_t(r.samples_per_period);
    opt.periods_averaged = std::size_t(r.averaging_periods);
    opt.t0 = r.time.empty() ? 0.0 : r.time.front() - r.start_time;
    const analysis::OscillationFit fit = analysis::local_strain(r.layer_height, r.omega, opt);
    const std::size_t window = opt.periods_averaged * opt.samples_per_period;
    analysis::SweepPoint p;
    p.omega = r.omega;
    p.local_strain = fit.amplitude;
    p.phase = fit.phase;
    p.drive_strain = r.drive_strain;
    p.coordination = mean_of_last(r.coordination, window);
    p.slipping_ratio = mean_of_last(r.slipping_ratio, window);
    p.kinetic_energy = mean_of_last(r.layer_kinetic, window);
    points.push_back(p);
    for (std::size_t c = 0; c < std::size(kConfinement); ++c)
      confinement[c].push_back(kConfinement[c].get(r));
    if (opt.samples_per_period > 6) {
      analysis::OscillationOptions with_harmonics = opt;
      with_harmonics.harmonics = std::max(3, opt.harmonics);
      const analysis::OscillationFit h =
          analysis::local_strain(r.layer_height, r.omega, with_harmonics);
      second.push_back(h.fit.harmonic_amplitudes.at(1));
      third.push_back(h.fit.harmonic_amplitudes.at(2));
    } else {
      second.push_back(kNaN);
      third.push_back(kNaN);
    }
    unconfined += r.confined ? 0 : 1;
    fits.push_back({{"omega", r.omega},
                    {"mean_layer_height", fit.mean},
                    {"variance_explained", fit.fit.variance_explained},
                    {"amplitude_stderr", fit.fit.amplitude_stderr}});
    layer_mass = r.layer_mass;
    sample_mass = r.sample_mass;
    strain_sum += r.drive_strain;
  }
  const analysis::Spectrum s = analysis::build_spectrum(points);
  Artifact a;
  a.summary = {{"stress", sweep.summary.at("stress")},
               {"amplitude", sweep.summary.at("amplitude")},
               {"friction", sweep.summary.at("friction")},
               {"layer_mass", layer_mass},
               {"sample_mass", sample_mass},
               {"drive_strain", steps ? strain_sum / double(steps) : kNaN},
               {"unconfined_steps", unconfined},
               {"fits", fits}};
  ColumnTable table = analysis::to_table(s);
  for (std::size_t c = 0; c < std::size(kConfinement); ++c) {
    table.names.push_back(kConfinement[c].name);
    table.units.push_back(kConfinement[c].unit);
    table.columns.push_back(std::move(confinement[c]));
  }
  table.names.insert(table.names.end(), {"local_strain_h2", "local_strain_h3"});
  table.units.insert(table.units.end(), {"", ""});
  table.columns.push_back(std::move(second));
  table.columns.push_back(std::move(third));
  a.add_table("spectrum", std::move(table));
  return a;
}

/// Whether each spectrum row is a step that kept its confinement.
std::vector<bool> confined_rows(const Artifact& a) {
  const ColumnTable& t = a.table("spectrum");
  const std::vector<double>& c = t.column("confined");
  std::vector<bool> out(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) out[k] = c[k] != 0;
  return out;
}

analysis::Spectrum spectrum_from(const Artifact& a) {
  const ColumnTable& t = a.table("spectrum");
  analysis::Spectrum s;
  s.omega = t.column("omega");
  s.local_strain = t.column("local_strain");
  s.phase = t.column("phase");
  s.drive_strain = t.column("drive_strain");
  s.transfer = t.column("transfer");
  s.coordination = t.column("coordination");
  s.slipping_ratio = t.column("slipping_ratio");
  s.kinetic_energy = t.column("kinetic_energy");
  return s;
}

Json carry(const Artifact& from) {
  Json out;
  for (const char* k :
       {"stress", "amplitude", "friction", "drive_strain", "layer_mass", "sample_mass"})
    if (from.summary.contains(k)) out[k] = from.summary.at(k);
  return out;
}

/// The spectrum without the rows `keep` leaves out.
analysis::Spectrum select_rows(const analysis::Spectrum& s, const std::vector<bool>& keep) {
  analysis::Spectrum out;
  auto take = [&](const std::vector<double>& from, std::vector<double>& to) {
    if (from.empty()) return;
    for (std::size_t k = 0; k < from.size(); ++k)
      if (keep[k]) to.push_back(from[k]);
  };
  take(s.omega, out.omega);
  take(s.local_strain, out.local_strain);
  take(s.phase, out.phase);
  take(s.drive_strain, out.drive_strain);
  take(s.transfer, out.transfer);
  take(s.coordination, out.coordination);
  take(s.slipping_ratio, out.slipping_ratio);
  take(s.kinetic_energy, out.kinetic_energy);
  return out;
}

Artifact peaks(const NodeSpec& node, const std::vector<Artifact>& in) {
  const analysis::PeakOptions opt = params::peaks_from_json(node.params);
  const bool include_unconfined = node.params.at("include_unconfined");
  Artifact a;
  a.summary = carry(in.at(0));
  const analysis::Spectrum full = spectrum_from(in.at(0));
  std::vector<bool> keep = confined_rows(in.at(0));
  std::vector<double> excluded;
  for (std::size_t k = 0; k < keep.size(); ++k) {
    if (include_unconfined) keep[k] = true;
    if (!keep[k]) excluded.push_back(full.omega[k]);
  }
  a.summary["include_unconfined"] = include_unconfined;
  a.summary["excluded_unconfined_omegas"] = excluded;
  try {
    const analysis::PeakSearch search = analysis::find_peaks(select_rows(full, keep), opt);
    a.summary["available"] = true;
    a.summary["no_peak_reason"] = search.no_peak_reason;
    a.add_table("peaks", analysis::to_table(search));
  } catch (const InputError& e) {
    a.summary["available"] = false;
    a.summary["reason"] = e.what();
  }
  return a;
}

std::vector<analysis::Peak> peaks_from(const Artifact& a) {
  std::vector<analysis::Peak> out;
  if (!a.has_table("peaks")) return out;
  const ColumnTable& t = a.table("peaks");
  const auto& omega = t.column("omega");
  for (std::size_t k = 0; k < omega.size(); ++k) {
    analysis::Peak p;
    p.omega = omega[k];
    p.height = t.column("height")[k];
    p.omega_uncertainty = t.column("omega_uncertainty")[k];
    p.height_uncertainty = t.column("height_uncertainty")[k];
    p.prominence = t.column("prominence")[k];
    p.grid_index = std::size_t(t.column("grid_index")[k]);
    p.grid_omega = t.column("grid_omega")[k];
    p.grid_height = t.column("grid_height")[k];
    p.refined = t.column("refined")[k] != 0;
    out.push_back(p);
  }
  return out;
}

Artifact mode_tracking(const NodeSpec& node, const std::vector<Artifact>& in) {
  std::vector<analysis::AmplitudeStep> steps;
  std::vector<double> amplitudes;
  for (const Artifact& p : in) {
    steps.push_back({p.summary.at("drive_strain").get<double>(), peaks_from(p)});
    amplitudes.push_back(p.summary.at("amplitude"));
  }
  Json meta = {{"stress", in.at(0).summary.at("stress")},
               {"friction", in.at(0).summary.at("friction")},
               {"amplitudes", amplitudes}};
  analysis::TrackingOptions opt;
  opt.max_relative_shift = node.params.at("max_relative_shift");
  analysis::ModeTracking tracking;
  try {
    tracking = analysis::track_modes(steps, opt);
  } catch (const InputError& e) {
    return unavailable(meta, e.what());
  }
  Artifact a;
  a.summary = meta;
  a.summary["available"] = true;
  a.summary["modes"] = tracking;
  a.add_table("modes", analysis::to_table(tracking));
  // Softening onset of each mode.
  const analysis::SofteningOptions soft = params::softening_from_json(node.params.at("softening"));
  const auto axis = node.params.at("softening_axis") == "local_strain"
                        ? analysis::StrainAxis::LocalStrain
                        : analysis::StrainAxis::DriveStrain;
  std::vector<double> id, onset, plateau, threshold;
  Json notes = Json::object();
  for (const analysis::TrackedMode& m : tracking.modes) {
    id.push_back(m.id);
    try {
      const analysis::SofteningOnset s = analysis::softening_onset(m, axis, soft);
      onset.push_back(s.onset ? *s.onset : kNaN);
      plateau.push_back(s.plateau_omega);
      threshold.push_back(s.threshold_omega);
      if (!s.note.empty()) notes[std::to_string(m.id)] = s.note;
    } catch (const InputError& e) {
      onset.push_back(kNaN);
      plateau.push_back(kNaN);
      threshold.push_back(kNaN);
      notes[std::to_string(m.id)] = e.what();
    }
  }
  a.summary["softening_notes"] = notes;
  a.add_table("softening", {{"mode_id", "onset", "plateau_omega", "threshold_omega"},
                            {"", "", "rad s-1", "rad s-1"},
                            {id, onset, plateau, threshold}});
  return a;
}

/// The tracked mode `id` of a mode-tracking artifact, or nullptr.
const analysis::TrackedMode* find_mode(const std::vector<analysis::TrackedMode>& modes, int id) {
  for (const auto& m : modes)
    if (m.id == id) return &m;
  return nullptr;
}

std::vector<analysis::TrackedMode> modes_from(const Artifact& a) {
  std::vector<analysis::TrackedMode> out;
  if (!a.has_table("modes")) return out;
  const ColumnTable& t = a.table("modes");
  const auto& ids = t.column("mode_id");
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const int id = int(ids[r]);
    if (out.empty() || out.back().id != id) {
      out.emplace_back();
      out.back().id = id;
    }
    analysis::TrackedMode& m = out.back();
    m.steps.push_back(std::size_t(t.column("step")[r]));
    m.drive_strain.push_back(t.column("drive_strain")[r]);
    m.omega.push_back(t.column("omega")[r]);
    m.peak_height.push_back(t.column("peak_height")[r]);
  }
  return out;
}

/// The Hertz collapse of every tracked mode (a branch each) over the stresses of all sweep
/// groups that share a friction coefficient.
Artifact hertz_collapse(const NodeSpec& node, const std::vector<Artifact>& in) {
  const analysis::HertzScalingOptions opt = params::hertz_from_json(node.params.at("scaling"));
  const bool local = node.params.at("axis") == "local_strain";
  std::map<int, std::vector<analysis::ResonanceCurve>> branches;
  Json skipped = Json::array();
  for (const Artifact& t : in) {
    const double sigma = t.summary.at("stress");
    for (const analysis::TrackedMode& m : modes_from(t)) {
      if (m.omega.size() < 2) {
        skipped.push_back(
            msg("sigma = ", sigma, " Pa: mode ", m.id, " was seen at fewer than 2 amplitudes"));
        continue;
      }
      branches[m.id].push_back({sigma, local ? m.peak_height : m.drive_strain, m.omega});
    }
  }
  Artifact a;
  a.summary = {{"friction", in.at(0).summary.at("friction")},
               {"axis", local ? "local_strain" : "drive_strain"},
               {"skipped", skipped}};
  std::vector<double> b_mode, b_curves, b_scaled, b_unscaled, b_quality, b_overlap, b_overlap_u;
  std::vector<double> p_mode, p_stress, p_strain, p_omega;
  std::vector<double> m_mode, m_strain, m_omega, m_count;
  Json notes = Json::object();
  for (const auto& [mode, curves] : branches) {
    try {
      const analysis::HertzCollapse h = analysis::collapse_hertz(curves, opt);
      b_mode.push_back(mode);
      b_curves.push_back(double(curves.size()));
      b_scaled.push_back(h.spread_scaled);
      b_unscaled.push_back(h.spread_unscaled ? *h.spread_unscaled : kNaN);
      b_quality.push_back(h.quality ? *h.quality : kNaN);
      b_overlap.push_back(double(h.overlap_points_scaled));
      b_overlap_u.push_back(double(h.overlap_points_unscaled));
      if (!h.note.empty()) notes[std::to_string(mode)] = h.note;
      for (const auto& c : h.scaled)
        for (std::size_t k = 0; k < c.strain.size(); ++k) {
          p_mode.push_back(mode);
          p_stress.push_back(c.stress);
          p_strain.push_back(c.strain[k]);
          p_omega.push_back(c.omega[k]);
        }
      for (std::size_t k = 0; k < h.master_strain.size(); ++k) {
        m_mode.push_back(mode);
        m_strain.push_back(h.master_strain[k]);
        m_omega.push_back(h.master_omega[k]);
        m_count.push_back(h.master_count[k]);
      }
    } catch (const InputError& e) {
      notes[std::to_string(mode)] = e.what();
    }
  }
  a.summary["available"] = !b_mode.empty();
  if (b_mode.empty()) a.summary["reason"] = "no mode was tracked at two or more stresses";
  a.summary["notes"] = notes;
  a.add_table("collapse",
              {{"mode_id", "curves", "spread_scaled", "spread_unscaled", "quality",
                "overlap_points_scaled", "overlap_points_unscaled"},
               {"", "", "", "", "", "", ""},
               {b_mode, b_curves, b_scaled, b_unscaled, b_quality, b_overlap, b_overlap_u}});
  a.add_table("scaled", {{"mode_id", "stress", "scaled_strain", "scaled_omega"},
                         {"", "Pa", "", "rad s-1"},
                         {p_mode, p_stress, p_strain, p_omega}});
  a.add_table("master", {{"mode_id", "master_strain", "master_omega", "master_count"},
                         {"", "", "rad s-1", ""},
                         {m_mode, m_strain, m_omega, m_count}});
  return a;
}

Artifact layer_stats(const NodeSpec& node, const std::vector<Artifact>& in) {
  const int mode = node.params.at("mode");
  const bool include_unconfined = node.params.at("include_unconfined");
  const Artifact& tracking = in.at(0);
  Json meta = {{"stress", tracking.summary.at("stress")},
               {"friction", tracking.summary.at("friction")},
               {"mode", mode}};
  const auto modes = modes_from(tracking);
  const analysis::TrackedMode* m = find_mode(modes, mode);
  if (!m) return unavailable(meta, msg("mode ", mode, " was not found in any sweep"));
  std::vector<double> amplitude, drive, omega, local, z, scr, v_drive, v_paper, ratio_paper, v_peak,
      ratio_peak;
  for (std::size_t j = 0; j < m->steps.size(); ++j) {
    const Artifact& spec = in.at(1 + m->steps[j]);
    const analysis::Spectrum s = spectrum_from(spec);
    // The grid frequency nearest the refined resonance: the statistics are measured there
    // (among the steps that kept their confinement, as the peak search saw them).
    const std::vector<bool> confined = confined_rows(spec);
    std::size_t best = s.size();
    for (std::size_t k = 0; k < s.size(); ++k)
      if ((include_unconfined || confined[k]) &&
          (best == s.size() ||
           std::abs(s.omega[k] - m->omega[j]) < std::abs(s.omega[best] - m->omega[j])))
        best = k;
    if (best == s.size()) continue;
    const double a_drive = spec.summary.at("amplitude");
    const double layer_mass = spec.summary.at("layer_mass");
    const double sample_mass = spec.summary.at("sample_mass");
    const double energy = s.kinetic_energy[best];  // the layer's, averaged over N' periods
    // As printed: E_kin = 1/2 M_g v_local^2 with M_g the packing's mass.
    const double paper = sample_mass > 0 ? std::sqrt(2 * energy / sample_mass) : kNaN;
    // Peak-consistent: a layer oscillating as v_0 sin(omega t) has a mean kinetic energy
    // 1/4 M_layer v_0^2, so v_0 compares with the wall's peak omega A (1 for a rigid layer).
    const double peak = layer_mass > 0 ? std::sqrt(4 * energy / layer_mass) : kNaN;
    const double wall = m->omega[j] * a_drive;  // paper: v_drive = omega A
    amplitude.push_back(a_drive);
    drive.push_back(s.drive_strain[best]);
    omega.push_back(m->omega[j]);
    local.push_back(s.local_strain[best]);
    z.push_back(s.coordination[best]);
    scr.push_back(s.slipping_ratio[best]);
    v_drive.push_back(wall);
    v_paper.push_back(paper);
    ratio_paper.push_back(paper / wall);
    v_peak.push_back(peak);
    ratio_peak.push_back(peak / wall);
  }
  Artifact a;
  a.summary = meta;
  a.summary["available"] = true;
  a.add_table("layer", {{"amplitude", "drive_strain", "omega", "local_strain", "coordination",
                         "slipping_ratio", "v_drive", "v_local_paper", "velocity_ratio_paper",
                         "v_local_peak", "velocity_ratio_peak"},
                        {"m", "", "rad s-1", "", "", "", "m s-1", "m s-1", "", "m s-1", ""},
                        {amplitude, drive, omega, local, z, scr, v_drive, v_paper, ratio_paper,
                         v_peak, ratio_peak}});
  return a;
}

}  // namespace

StageResult run_analysis_stage(const Campaign& c, const NodeSpec& node, StageEnv& env,
                               const std::string& staging) {
  const std::vector<Artifact> in = inputs_of(c, node, env);
  Artifact out;
  switch (node.kind) {
    case StageKind::moduli:
      out = moduli(node, in);
      break;
    case StageKind::moduli_vs_stress:
      out = moduli_vs_stress(node, in);
      break;
    case StageKind::spectrum:
      out = spectrum(node, in);
      break;
    case StageKind::peaks:
      out = peaks(node, in);
      break;
    case StageKind::mode_tracking:
      out = mode_tracking(node, in);
      break;
    case StageKind::hertz_collapse:
      out = hertz_collapse(node, in);
      break;
    case StageKind::layer_stats:
      out = layer_stats(node, in);
      break;
    case StageKind::mode_shapes:
      out = mode_shapes(node, in);
      break;
    case StageKind::resonance_modulus:
      out = resonance_modulus(node, in);
      break;
    default:
      GS_ASSERT(false, "not an analysis stage: ", to_string(node.kind));
  }
  write_artifact_file(staging + "/" + kDataFile, out);
  if (env.progress) env.progress({1.0, 0, 0, "done"});
  return {};
}

}  // namespace gs::pipeline
