#include "analysis/columns.hpp"

#include <limits>
#include <string>

namespace gs::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double value_or_nan(const std::optional<double>& v) {
  return v ? *v : kNaN;
}

/// Copies every column of `from` into `to` with a name prefix (one-row tables only).
void append_prefixed(Table& to, const Table& from, const std::string& prefix) {
  for (std::size_t c = 0; c < from.cols(); ++c)
    to.add_column(prefix + from.names()[c], from.column(c));
}

}  // namespace

Table to_table(const SineFit& f) {
  Table t;
  t.add_scalar("omega", f.omega);
  t.add_scalar("amplitude", f.amplitude);
  t.add_scalar("phase", f.phase);
  t.add_scalar("offset", f.offset);
  t.add_scalar("amplitude_stderr", f.amplitude_stderr);
  t.add_scalar("phase_stderr", f.phase_stderr);
  t.add_scalar("residual_rms", f.residual_rms);
  t.add_scalar("variance_explained", f.variance_explained);
  t.add_scalar("samples", static_cast<double>(f.samples));
  for (std::size_t k = 0; k < f.harmonic_amplitudes.size(); ++k) {
    t.add_scalar("amplitude_" + std::to_string(k + 1), f.harmonic_amplitudes[k]);
    t.add_scalar("phase_" + std::to_string(k + 1), f.harmonic_phases[k]);
  }
  return t;
}

Table to_table(const OscillationFit& f) {
  Table t;
  t.add_scalar("omega", f.omega);
  t.add_scalar("mean", f.mean);
  t.add_scalar("amplitude", f.amplitude);
  t.add_scalar("phase", f.phase);
  t.add_scalar("first_sample", static_cast<double>(f.first_sample));
  t.add_scalar("samples_used", static_cast<double>(f.samples_used));
  append_prefixed(t, to_table(f.fit), "fit_");
  return t;
}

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

Table to_table(const CycleFit& f) {
  Table t;
  t.add_scalar("slope", f.slope);
  t.add_scalar("intercept", f.intercept);
  t.add_scalar("slope_stderr", f.slope_stderr);
  t.add_scalar("r_squared", f.r_squared);
  t.add_scalar("slope_strain_rising", value_or_nan(f.slope_strain_rising));
  t.add_scalar("slope_strain_falling", value_or_nan(f.slope_strain_falling));
  t.add_scalar("loop_area", f.loop_area);
  t.add_scalar("hysteresis_ratio", f.hysteresis_ratio);
  t.add_scalar("samples", static_cast<double>(f.samples));
  return t;
}

Table to_table(const ElasticModuli& m) {
  Table t;
  t.add_scalar("relation", m.relation == CompressionRelation::PaperAsWritten ? 0.0 : 1.0);
  t.add_scalar("shear_relation", m.shear_relation == ShearRelation::PaperAsWritten ? 0.0 : 1.0);
  t.add_scalar("young", m.young);
  t.add_scalar("poisson", m.poisson);
  t.add_scalar("bulk", m.bulk);
  t.add_scalar("shear_modulus", m.shear_modulus);
  append_prefixed(t, to_table(m.compression), "compression_");
  append_prefixed(t, to_table(m.shear), "shear_");
  return t;
}

Table to_table(const PowerLawFit& f) {
  Table t;
  t.add_scalar("exponent", f.exponent);
  t.add_scalar("prefactor", f.prefactor);
  t.add_scalar("exponent_stderr", f.exponent_stderr);
  t.add_scalar("confidence", f.confidence);
  t.add_scalar("exponent_low", f.exponent_low);
  t.add_scalar("exponent_high", f.exponent_high);
  t.add_scalar("r_squared", f.r_squared);
  t.add_scalar("samples", static_cast<double>(f.samples));
  return t;
}

Table to_table(const SoundSpeed& s) {
  Table t;
  t.add_scalar("omega", s.omega);
  t.add_scalar("height", s.height);
  t.add_scalar("quarter_wavelengths", s.quarter_wavelengths);
  t.add_scalar("wavelength", s.wavelength);
  t.add_scalar("speed", s.speed);
  t.add_scalar("density", s.density);
  t.add_scalar("density_kind", s.density_kind == DensityKind::Grain ? 0.0 : 1.0);
  t.add_scalar("modulus", s.modulus);
  return t;
}

}  // namespace gs::analysis
