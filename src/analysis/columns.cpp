#include "analysis/columns.hpp"

#include <concepts>
#include <limits>
#include <string>

#include "analysis/fields.hpp"

namespace gs::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

/// Writes a scalar result's fields (analysis/fields.hpp) as the columns of a one-row table.
struct RowWriter {
  Table& out;
  std::string prefix;
  void operator()(const char* key, double v) const { out.add_scalar(prefix + key, v); }
  void operator()(const char* key, const std::optional<double>& v) const {
    out.add_scalar(prefix + key, value_or_nan(v));
  }
  template <std::integral I>
  void operator()(const char* key, I v) const {
    out.add_scalar(prefix + key, static_cast<double>(v));
  }
  void operator()(const char* key, const Choice& c) const { out.add_scalar(prefix + key, c.code); }
  void operator()(const char*, const Harmonics& h) const {
    for (std::size_t k = 0; k < h.amplitudes.size(); ++k) {
      out.add_scalar(prefix + "amplitude_" + std::to_string(k + 1), h.amplitudes[k]);
      out.add_scalar(prefix + "phase_" + std::to_string(k + 1), h.phases[k]);
    }
  }
  template <ScalarResult T>
  void operator()(const char* key, const T& nested) const {
    fields(nested, RowWriter{out, prefix + key + "_"});
  }
};

}  // namespace

template <ScalarResult T>
Table to_table(const T& result) {
  Table t;
  fields(result, RowWriter{t, ""});
  return t;
}
template Table to_table(const SineFit&);
template Table to_table(const OscillationFit&);
template Table to_table(const CycleFit&);
template Table to_table(const ElasticModuli&);
template Table to_table(const PowerLawFit&);
template Table to_table(const SoundSpeed&);

Table to_table(const ModeShape& m) {
  Table t;
  t.add_column("y", m.y);
  t.add_column("mean_height", m.mean_height);
  t.add_column("amplitude", m.amplitude);
  t.add_column("phase", m.phase);
  t.add_column("signed_amplitude", m.signed_amplitude);
  return t;
}

Table to_table(const Spectrum& s) {
  Table t;
  t.add_column("omega", s.omega);
  t.add_column("local_strain", s.local_strain);
  t.add_column("phase", s.phase);
  t.add_column("drive_strain", s.drive_strain);
  t.add_column("transfer", s.transfer);
  if (!s.coordination.empty()) t.add_column("coordination", s.coordination);
  if (!s.slipping_ratio.empty()) t.add_column("slipping_ratio", s.slipping_ratio);
  if (!s.kinetic_energy.empty()) t.add_column("kinetic_energy", s.kinetic_energy);
  return t;
}

Table to_table(const PeakSearch& s) {
  std::vector<double> omega, height, unc, hunc, prom, gi, gw, gh, width, q, refined, clipped, fp,
      rms;
  for (const Peak& p : s.peaks) {
    omega.push_back(p.omega);
    height.push_back(p.height);
    unc.push_back(p.omega_uncertainty);
    hunc.push_back(p.height_uncertainty);
    prom.push_back(p.prominence);
    gi.push_back(static_cast<double>(p.grid_index));
    gw.push_back(p.grid_omega);
    gh.push_back(p.grid_height);
    width.push_back(value_or_nan(p.half_power_width));
    q.push_back(value_or_nan(p.q_factor));
    refined.push_back(p.refined ? 1.0 : 0.0);
    clipped.push_back(p.window_clipped ? 1.0 : 0.0);
    fp.push_back(static_cast<double>(p.fit_points));
    rms.push_back(p.fit_residual_rms);
  }
  Table t;
  t.add_column("omega", omega);
  t.add_column("height", height);
  t.add_column("omega_uncertainty", unc);
  t.add_column("height_uncertainty", hunc);
  t.add_column("prominence", prom);
  t.add_column("grid_index", gi);
  t.add_column("grid_omega", gw);
  t.add_column("grid_height", gh);
  t.add_column("half_power_width", width);
  t.add_column("q_factor", q);
  t.add_column("refined", refined);
  t.add_column("window_clipped", clipped);
  t.add_column("fit_points", fp);
  t.add_column("fit_residual_rms", rms);
  return t;
}

Table to_table(const ModeTracking& tr) {
  std::vector<double> id, step, drive, omega, height, fate, merged, end;
  for (const TrackedMode& m : tr.modes) {
    for (std::size_t k = 0; k < m.steps.size(); ++k) {
      id.push_back(m.id);
      step.push_back(static_cast<double>(m.steps[k]));
      drive.push_back(m.drive_strain[k]);
      omega.push_back(m.omega[k]);
      height.push_back(m.peak_height[k]);
      fate.push_back(static_cast<double>(m.fate));
      merged.push_back(m.merged_into ? *m.merged_into : -1.0);
      end.push_back(m.end_step ? static_cast<double>(*m.end_step) : -1.0);
    }
  }
  Table t;
  t.add_column("mode_id", id);
  t.add_column("step", step);
  t.add_column("drive_strain", drive);
  t.add_column("omega", omega);
  t.add_column("peak_height", height);
  t.add_column("fate", fate);
  t.add_column("merged_into", merged);
  t.add_column("end_step", end);
  return t;
}

Table to_table(const SofteningOnset& s) {
  Table t;
  t.add_scalar("onset", value_or_nan(s.onset));
  t.add_scalar("plateau_omega", s.plateau_omega);
  t.add_scalar("threshold_omega", s.threshold_omega);
  t.add_scalar("bracket_index", s.onset ? static_cast<double>(s.bracket_index) : -1.0);
  return t;
}

Table to_table(const HertzCollapse& h) {
  Table t;
  t.add_column("master_strain", h.master_strain);
  t.add_column("master_omega", h.master_omega);
  t.add_column("master_count", h.master_count);
  return t;
}

Table collapse_summary_table(const HertzCollapse& h) {
  Table t;
  t.add_scalar("spread_scaled", h.spread_scaled);
  t.add_scalar("spread_unscaled", value_or_nan(h.spread_unscaled));
  t.add_scalar("quality", value_or_nan(h.quality));
  t.add_scalar("overlap_points_scaled", static_cast<double>(h.overlap_points_scaled));
  t.add_scalar("overlap_points_unscaled", static_cast<double>(h.overlap_points_unscaled));
  return t;
}

}  // namespace gs::analysis
