#include "pipeline/stages/mode_shapes.hpp"

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "analysis/local_strain.hpp"
#include "core/error.hpp"
#include "pipeline/stages/sweep_records.hpp"

namespace gs::pipeline {

using Json = nlohmann::json;

namespace {

/// Mean of the last `count` values.
double tail_mean(const std::vector<Real>& v, std::size_t count) {
  const std::size_t first = v.size() - std::min(count, v.size());
  double sum = 0;
  for (std::size_t k = first; k < v.size(); ++k) sum += v[k];
  return v.size() > first ? sum / double(v.size() - first) : 0.0;
}

/// |profile| of the ideal modes of a uniform column of height 1, at relative height h: the
/// strain of lambda/4 and 3 lambda/4 modes with a node at the top and an antinode at the bottom,
/// and of the lambda/2 mode with antinodes at both ends (node in the middle).
struct Ideal {
  const char* name;
  double (*strain)(double h);
};
const Ideal kIdeal[] = {
    {"lambda_quarter", [](double h) { return std::abs(std::cos(0.5 * std::numbers::pi * h)); }},
    {"three_quarter_lambda",
     [](double h) { return std::abs(std::cos(1.5 * std::numbers::pi * h)); }},
    {"lambda_half", [](double h) { return std::abs(std::cos(std::numbers::pi * h)); }},
};

}  // namespace

Artifact mode_shapes(const NodeSpec& node, const std::vector<Artifact>& in) {
  const Artifact& sweep = in.at(0);
  const Artifact& peaks = in.at(1);
  const bool include_unconfined = node.params.at("include_unconfined");
  analysis::OscillationOptions opt;
  opt.harmonics = node.params.at("harmonics");
  opt.edge = node.params.at("edge") == "trim" ? analysis::EdgeMode::Trim
                                              : analysis::EdgeMode::LinearExtrapolate;
  Artifact a;
  a.summary = {{"stress", sweep.summary.at("stress")},
               {"amplitude", sweep.summary.at("amplitude")},
               {"friction", sweep.summary.at("friction")},
               {"boundary", sweep.summary.value("boundary", "")}};
  const std::vector<double> resonance =
      peaks.has_table("peaks") ? peaks.table("peaks").column("omega") : std::vector<double>{};
  const std::size_t steps = sweep_step_count(sweep);
  const std::vector<double>& step_omega = sweep.table("steps").column("omega");
  const std::vector<double>& confined = sweep.table("steps").column("confined");
  std::vector<double> strain_cols[8], disp_cols[7];
  Json skipped = Json::array();
  for (std::size_t m = 0; m < resonance.size(); ++m) {
    // The stored step nearest the resonance (among the confined ones unless asked otherwise).
    std::size_t best = steps;
    for (std::size_t k = 0; k < steps; ++k)
      if ((include_unconfined || confined[k] != 0) &&
          (best == steps ||
           std::abs(step_omega[k] - resonance[m]) < std::abs(step_omega[best] - resonance[m])))
        best = k;
    const protocols::AcStepRecord r =
        best == steps ? protocols::AcStepRecord{} : sweep_step(sweep, best);
    if (best == steps || r.slab_y.size() < 2) {
      skipped.push_back(msg("resonance ", m, " at ", resonance[m],
                            " rad/s: no confined step with at least two slabs"));
      continue;
    }
    opt.samples_per_period = std::size_t(r.samples_per_period);
    opt.periods_averaged = std::size_t(r.averaging_periods);
    opt.t0 = r.time.empty() ? 0.0 : r.time.front() - r.start_time;
    const std::size_t window = opt.periods_averaged * opt.samples_per_period;
    const std::size_t samples = r.time.size(), slabs = r.slab_y.size();
    const double floor_y = tail_mean(r.bottom_y, window);
    const double height = tail_mean(r.top_y, window) - floor_y;
    try {
      // Strain between adjacent slabs: the height of each interval, as the local strain of
      // the probing layer is taken from its height.
      Eigen::MatrixXd intervals(Eigen::Index(samples), Eigen::Index(slabs - 1));
      std::vector<double> mid(slabs - 1);
      for (std::size_t s = 0; s + 1 < slabs; ++s) {
        for (std::size_t t = 0; t < samples; ++t)
          intervals(Eigen::Index(t), Eigen::Index(s)) = r.slab_y[s + 1][t] - r.slab_y[s][t];
        mid[s] = 0.5 * (tail_mean(r.slab_y[s], window) + tail_mean(r.slab_y[s + 1], window));
      }
      const analysis::ModeShape shape = analysis::mode_shape(intervals, mid, r.omega, opt);
      double largest = 0;
      for (double x : shape.amplitude) largest = std::max(largest, x);
      for (std::size_t s = 0; s + 1 < slabs; ++s) {
        const double h = (mid[s] - floor_y) / height;
        const double values[8] = {double(m),
                                  resonance[m],
                                  r.omega,
                                  h,
                                  shape.amplitude[s],
                                  shape.phase[s],
                                  shape.signed_amplitude[s],
                                  largest};
        for (int c = 0; c < 8; ++c) strain_cols[c].push_back(values[c]);
      }
      // Displacement of each slab about its mean.
      std::vector<double> amplitude(slabs), phase(slabs);
      std::size_t ref = 0;
      for (std::size_t s = 0; s < slabs; ++s) {
        const analysis::OscillationFit f = analysis::fit_oscillation(
            r.slab_y[s], r.omega, opt, analysis::Normalisation::DeviationFromMean);
        amplitude[s] = f.amplitude;
        phase[s] = f.phase;
        if (amplitude[s] > amplitude[ref]) ref = s;
      }
      for (std::size_t s = 0; s < slabs; ++s) {
        const double sign = std::cos(phase[s] - phase[ref]) >= 0 ? 1.0 : -1.0;
        const double values[7] = {double(m),
                                  resonance[m],
                                  r.omega,
                                  (tail_mean(r.slab_y[s], window) - floor_y) / height,
                                  amplitude[s],
                                  phase[s],
                                  sign * amplitude[s]};
        for (int c = 0; c < 7; ++c) disp_cols[c].push_back(values[c]);
      }
    } catch (const InputError& e) {
      skipped.push_back(msg("resonance ", m, " at ", resonance[m], " rad/s: ", e.what()));
    }
  }
  ColumnTable strain{{"resonance", "omega", "step_omega", "relative_height", "strain_amplitude",
                      "strain_phase", "signed_strain", "largest_strain"},
                     {"", "rad s-1", "rad s-1", "", "", "rad", "", ""},
                     {}};
  for (auto& c : strain_cols) strain.columns.push_back(std::move(c));
  // The ideal profiles, scaled to the measured largest strain of each resonance.
  for (const Ideal& ideal : kIdeal) {
    std::vector<double> v;
    for (std::size_t row = 0; row < strain.columns[0].size(); ++row)
      v.push_back(strain.columns[7][row] * ideal.strain(strain.columns[3][row]));
    strain.names.push_back(ideal.name);
    strain.units.push_back("");
    strain.columns.push_back(std::move(v));
  }
  a.add_table("strain_profile", std::move(strain));
  ColumnTable displacement{{"resonance", "omega", "step_omega", "relative_height",
                            "displacement_amplitude", "displacement_phase", "signed_displacement"},
                           {"", "rad s-1", "rad s-1", "", "m", "rad", "m"},
                           {}};
  for (auto& c : disp_cols) displacement.columns.push_back(std::move(c));
  a.add_table("displacement_profile", std::move(displacement));
  a.summary["resonances"] = resonance;
  a.summary["skipped"] = skipped;
  return a;
}

}  // namespace gs::pipeline
