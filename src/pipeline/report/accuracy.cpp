#include "pipeline/report/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "analysis/onset.hpp"
#include "core/error.hpp"
#include "io/atomic_write.hpp"
#include "pipeline/embedded_plot_script.hpp"
#include "pipeline/report/csv_table.hpp"
#include "pipeline/report/python_runner.hpp"
#include "pipeline/stages/state_files.hpp"

namespace gs::pipeline {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kVariantSeparator = "--";

/// The node of `kind` whose first input is `input`, or npos.
std::size_t consumer_of(const Campaign& c, std::size_t input, StageKind kind) {
  for (std::size_t k = 0; k < c.nodes.size(); ++k)
    if (c.nodes[k].kind == kind && !c.nodes[k].inputs.empty() && c.nodes[k].inputs[0] == input)
      return k;
  return Campaign::npos;
}

bool same_point(const NodeCoordinates& a, const NodeCoordinates& b) {
  return a.seed == b.seed && a.stress == b.stress && a.amplitude == b.amplitude &&
         a.friction == b.friction;
}

Artifact entry_artifact(const Campaign& c, const CacheStore& store, std::size_t node) {
  const NodeSpec& n = c.nodes.at(node);
  if (store.check(n.key).state != CacheStore::State::valid)
    throw InputError(
        msg(n.label, " is not computed in ", store.root(), " (run the workflow first)"));
  return load_entry_artifact(store, n.key);
}

SweepCost cost_of(const Campaign& c, const CacheStore& store, std::size_t sweep_node) {
  const Artifact a = entry_artifact(c, store, sweep_node);
  SweepCost out;
  const std::int64_t beads = c.nodes[sweep_node].beads;
  if (a.summary.contains("cost")) {
    const nlohmann::json& j = a.summary.at("cost");
    out.executed_steps = j.at("executed_steps");
    out.spectrum_steps = j.at("spectrum_steps");
    out.dem_steps = j.at("dem_steps");
    out.simulated_time = j.at("simulated_time");
    out.wall_seconds = j.at("wall_seconds");
  } else {
    // A sweep stored before its artifact carried its cost: every step it drove is in its table.
    const auto& dem = a.table("steps").column("dem_steps");
    out.executed_steps = out.spectrum_steps = std::int64_t(dem.size());
    for (double d : dem) out.dem_steps += std::int64_t(d);
    const double dt = load_entry_state(store, c.nodes[sweep_node].key).settings.dt;
    out.simulated_time = double(out.dem_steps) * dt;
    for (double w : a.summary.value("wall_seconds_per_step", std::vector<double>{}))
      out.wall_seconds += w;
  }
  out.bead_steps = out.dem_steps * beads;
  return out;
}

struct SweepResult {
  std::vector<SweepMeasurement> peaks;  ///< by increasing frequency
  double drive_strain = kNaN;
  SweepCost cost;
};

SweepResult measure(const Campaign& c, const CacheStore& store, std::size_t sweep_node) {
  SweepResult r;
  r.cost = cost_of(c, store, sweep_node);
  const std::size_t spectrum_node = consumer_of(c, sweep_node, StageKind::spectrum);
  const std::size_t peaks_node = spectrum_node == Campaign::npos
                                     ? Campaign::npos
                                     : consumer_of(c, spectrum_node, StageKind::peaks);
  if (peaks_node == Campaign::npos)
    throw InputError(msg(c.nodes[sweep_node].label, " has no spectrum and peaks nodes"));
  const Artifact spec = entry_artifact(c, store, spectrum_node);
  const Artifact pk = entry_artifact(c, store, peaks_node);
  r.drive_strain = spec.summary.value("drive_strain", kNaN);
  if (!pk.has_table("peaks")) return r;
  const ColumnTable& s = spec.table("spectrum");
  const auto& so = s.column("omega");
  const auto& sz = s.column("coordination");
  const auto& sr = s.column("slipping_ratio");
  const auto& sl = s.column("local_strain");  // by increasing omega (analysis::build_spectrum)
  std::size_t previous_top = 0;
  const ColumnTable& t = pk.table("peaks");
  const auto& om = t.column("omega");
  for (std::size_t k = 0; k < om.size(); ++k) {
    SweepMeasurement m;
    m.omega = om[k];
    m.omega_uncertainty = t.column("omega_uncertainty")[k];
    m.local_strain = t.column("height")[k];
    m.local_strain_uncertainty = t.column("height_uncertainty")[k];
    m.q_factor = t.column("q_factor")[k];
    m.refined = t.column("refined")[k] != 0;
    std::size_t best = 0;
    for (std::size_t j = 1; j < so.size(); ++j)
      if (std::abs(so[j] - m.omega) < std::abs(so[best] - m.omega)) best = j;
    m.coordination = so.empty() ? kNaN : sz[best];
    m.slipping_ratio = so.empty() ? kNaN : sr[best];
    m.onset = kNaN;
    if (!so.empty()) {
      // The grid maximum at this peak: from its nearest step, uphill.
      std::size_t top = best;
      for (bool moved = true; moved;) {
        moved = false;
        if (top + 1 < sl.size() && sl[top + 1] > sl[top])
          ++top, moved = true;
        else if (top > previous_top && sl[top - 1] > sl[top])
          --top, moved = true;
      }
      m.onset = analysis::resonance_onset(so, sl, std::min(previous_top, top), top);
      previous_top = top;
    }
    r.peaks.push_back(m);
  }
  return r;
}

}  // namespace

AccuracyComparison compare_sweeps(const Campaign& c, const CacheStore& store, int modes) {
  AccuracyComparison out;
  for (std::size_t v = 0; v < c.nodes.size(); ++v) {
    const NodeSpec& vn = c.nodes[v];
    if (vn.kind != StageKind::sweep) continue;
    const std::size_t sep = vn.at.sweep.find(kVariantSeparator);
    if (sep == std::string::npos) continue;
    const std::string reference = vn.at.sweep.substr(0, sep);
    std::size_t r = Campaign::npos;
    for (std::size_t k = 0; k < c.nodes.size(); ++k)
      if (c.nodes[k].kind == StageKind::sweep && c.nodes[k].at.sweep == reference &&
          same_point(c.nodes[k].at, vn.at))
        r = k;
    if (r == Campaign::npos) {
      out.notes.push_back(msg(vn.label, ": no sweep named \"", reference,
                              "\" at the same seed, stress, amplitude and friction"));
      continue;
    }
    SweepResult ref, var;
    try {
      ref = measure(c, store, r);
      var = measure(c, store, v);
    } catch (const InputError& e) {
      // A variant that failed (a time step past stability, say) is a point of the front too.
      out.notes.push_back(msg(vn.label, ": not compared: ", e.what()));
      continue;
    }
    // A maximum the cubic could not place is no measurement to compare with, unless the
    // reference has nothing better (a short grid): then its grid maxima are used, and said.
    if (std::any_of(ref.peaks.begin(), ref.peaks.end(),
                    [](const SweepMeasurement& m) { return m.refined; }))
      std::erase_if(ref.peaks, [](const SweepMeasurement& m) { return !m.refined; });
    else if (!ref.peaks.empty())
      out.notes.push_back(
          msg(c.nodes[r].label, ": no peak the cubic placed; compared at its grid maxima"));
    if (ref.peaks.empty())
      out.notes.push_back(msg(c.nodes[r].label, ": the reference has no peak"));
    for (int mode = 0; mode < modes && std::size_t(mode) < ref.peaks.size(); ++mode) {
      AccuracyRow row;
      row.reference = reference;
      row.variant = vn.at.sweep.substr(sep + 2);
      row.seed = vn.at.seed;
      row.stress = vn.at.stress;
      row.amplitude = vn.at.amplitude;
      row.friction = vn.at.friction;
      row.drive_strain = ref.drive_strain;
      row.mode = mode;
      row.ref = ref.peaks[std::size_t(mode)];
      row.ref_cost = ref.cost;
      row.var_cost = var.cost;
      row.simulated_time_ratio = ref.cost.simulated_time / var.cost.simulated_time;
      row.dem_step_ratio = double(ref.cost.dem_steps) / double(var.cost.dem_steps);
      // The variant's peak nearest the reference's: a variant may miss or add a small one.
      const SweepMeasurement* best = nullptr;
      for (const SweepMeasurement& m : var.peaks)
        if (!best || std::abs(m.omega - row.ref.omega) < std::abs(best->omega - row.ref.omega))
          best = &m;
      if (best) {
        row.matched = true;
        row.var = *best;
        row.omega_error = (best->omega - row.ref.omega) / row.ref.omega;
        row.strain_error = (best->local_strain - row.ref.local_strain) / row.ref.local_strain;
        row.onset_error = (best->onset - row.ref.onset) / row.ref.onset;
      } else {
        row.var = {kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, false};
        row.omega_error = row.strain_error = row.onset_error = kNaN;
        out.notes.push_back(msg(vn.label, ": no peak to compare with mode ", mode));
      }
      out.rows.push_back(row);
    }
  }
  return out;
}

void write_accuracy_tables(const AccuracyComparison& c, const std::string& dir) {
  std::filesystem::create_directories(dir);
  CsvTable csv({"reference",
                "variant",
                "seed",
                "stress_Pa",
                "amplitude_m",
                "friction",
                "drive_strain",
                "mode",
                "omega_ref_rad_s",
                "omega_ref_uncertainty_rad_s",
                "omega_rad_s",
                "omega_uncertainty_rad_s",
                "omega_error",
                "local_strain_ref",
                "local_strain_ref_uncertainty",
                "local_strain",
                "local_strain_uncertainty",
                "local_strain_error",
                "onset_ref_rad_s",
                "onset_rad_s",
                "onset_error",
                "q_ref",
                "q",
                "coordination_ref",
                "coordination",
                "slipping_ratio_ref",
                "slipping_ratio",
                "executed_steps_ref",
                "executed_steps",
                "dem_steps_ref",
                "dem_steps",
                "bead_steps_ref",
                "bead_steps",
                "simulated_time_ref_s",
                "simulated_time_s",
                "simulated_time_ratio",
                "dem_step_ratio",
                "wall_seconds_ref",
                "wall_seconds"});
  auto n = [](double x) { return CsvTable::cell(x); };
  for (const AccuracyRow& r : c.rows)
    csv.add({CsvTable::cell(r.reference),
             CsvTable::cell(r.variant),
             n(double(r.seed)),
             n(r.stress),
             n(r.amplitude),
             n(r.friction),
             n(r.drive_strain),
             n(r.mode),
             n(r.ref.omega),
             n(r.ref.omega_uncertainty),
             n(r.var.omega),
             n(r.var.omega_uncertainty),
             n(r.omega_error),
             n(r.ref.local_strain),
             n(r.ref.local_strain_uncertainty),
             n(r.var.local_strain),
             n(r.var.local_strain_uncertainty),
             n(r.strain_error),
             n(r.ref.onset),
             n(r.var.onset),
             n(r.onset_error),
             n(r.ref.q_factor),
             n(r.var.q_factor),
             n(r.ref.coordination),
             n(r.var.coordination),
             n(r.ref.slipping_ratio),
             n(r.var.slipping_ratio),
             n(double(r.ref_cost.executed_steps)),
             n(double(r.var_cost.executed_steps)),
             n(double(r.ref_cost.dem_steps)),
             n(double(r.var_cost.dem_steps)),
             n(double(r.ref_cost.bead_steps)),
             n(double(r.var_cost.bead_steps)),
             n(r.ref_cost.simulated_time),
             n(r.var_cost.simulated_time),
             n(r.simulated_time_ratio),
             n(r.dem_step_ratio),
             n(r.ref_cost.wall_seconds),
             n(r.var_cost.wall_seconds)});
  csv.write(dir + "/accuracy.csv");

  std::string md =
      "| reference | variant | sigma [Pa] | eps_drive | mode | omega_ref [rad/s] | omega [rad/s] "
      "| omega error | eps_local error | onset error | ref eps_local 1 sigma | Z_c ref / var | "
      "SCR ref / var | steps ref / var | sim. time ratio | DEM-step ratio "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char line[640];
  for (const AccuracyRow& r : c.rows) {
    std::snprintf(
        line, sizeof line,
        "| %s | %s | %.4g | %.3g | %d | %.5g ± %.2g | %.5g ± %.2g | %+.2f %% | %+.2f %% "
        "| %+.2f %% | %.2f %% | %.3f / %.3f | %.3f / %.3f | %lld / %lld | %.1f | %.1f |\n",
        r.reference.c_str(), r.variant.c_str(), r.stress, r.drive_strain, r.mode + 1, r.ref.omega,
        r.ref.omega_uncertainty, r.var.omega, r.var.omega_uncertainty, 100 * r.omega_error,
        100 * r.strain_error, 100 * r.onset_error,
        100 * r.ref.local_strain_uncertainty / r.ref.local_strain, r.ref.coordination,
        r.var.coordination, r.ref.slipping_ratio, r.var.slipping_ratio,
        static_cast<long long>(r.ref_cost.executed_steps),
        static_cast<long long>(r.var_cost.executed_steps), r.simulated_time_ratio,
        r.dem_step_ratio);
    md += line;
  }
  for (const std::string& note : c.notes) md += "\n- " + note;
  md += "\n";
  io::write_text_atomically(dir + "/accuracy.md", md);
}

int draw_accuracy_figure(const std::string& dir, const std::string& python) {
  const std::string interpreter = find_plotting_python(python);
  const std::string script = dir + "/plot_accuracy.py";
  io::write_text_atomically(script, kPlotAccuracyScript);
  return run_child({interpreter, script, "--table", dir + "/accuracy.csv"});
}

}  // namespace gs::pipeline
