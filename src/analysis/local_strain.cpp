#include "analysis/local_strain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {

OscillationFit fit_oscillation(std::span<const double> values, double omega,
                               const OscillationOptions& options, Normalisation norm) {
  detail::require_positive(omega, "The drive angular frequency ω (rad/s)");
  if (options.samples_per_period < 2) {
    throw InputError(msg("samples_per_period is ", options.samples_per_period,
                         "; at least 2 samples per drive period are needed."));
  }
  if (options.periods_averaged < 1) {
    throw InputError("periods_averaged is 0; the averaging window must hold at least one period.");
  }
  const std::size_t window = options.samples_per_period * options.periods_averaged;
  detail::require_min_size(values, window, "The time series",
                           msg("to cover the averaging window of ", options.periods_averaged,
                               " periods × ", options.samples_per_period, " samples"));
  detail::require_finite(values, "The time series");

  const std::size_t n = values.size();
  const std::size_t start = n - window;
  double mean = 0.0;
  for (std::size_t i = start; i < n; ++i) mean += values[i];
  mean /= static_cast<double>(window);

  // q, then the residual q − trend written over the trend: the recipe needs two buffers.
  std::vector<double> q(n);
  if (norm == Normalisation::RelativeToMean) {
    if (!(mean > 0.0)) {
      throw InputError(msg("The mean layer height over the last ", options.periods_averaged,
                           " periods is ", mean,
                           " m; a positive height is needed to form the strain (l − ⟨l⟩)/⟨l⟩."));
    }
    const double inv_mean = 1.0 / mean;  // a multiply per sample instead of a divide
    for (std::size_t i = 0; i < n; ++i) q[i] = (values[i] - mean) * inv_mean;
  } else {
    for (std::size_t i = 0; i < n; ++i) q[i] = values[i] - mean;
  }

  std::size_t first = 0, end = 0;
  std::vector<double> residual;
  std::size_t offset = 0;  // index in `residual` of sample `first`
  if (options.edge == EdgeMode::Trim) {
    const std::size_t m = options.samples_per_period, h = m / 2;
    if (n < m + 1) {
      throw InputError(msg("The time series has ", n, " samples; at least ", m + 1,
                           " are needed for a centred one-period moving average."));
    }
    residual.resize(n - 2 * h);
    detail::moving_average_valid(q, m, residual.data());
    for (std::size_t k = 0; k < residual.size(); ++k) residual[k] = q[k + h] - residual[k];
    first = std::max(start, h);
    end = n - h;
    offset = first - h;
  } else {
    DetrendResult d = detrend_moving_average(q, options.samples_per_period, options.edge);
    first = std::max(start, d.first_index);
    end = d.first_index + d.residual.size();
    offset = first - d.first_index;
    residual = std::move(d.residual);
  }
  if (end <= first) {
    throw InputError(
        "The averaging window has no samples left after the moving-average edge "
        "treatment; supply more periods.");
  }
  const std::span<const double> fitted(residual.data() + offset, end - first);

  const double dt =
      2.0 * std::numbers::pi / (omega * static_cast<double>(options.samples_per_period));
  OscillationFit out;
  out.omega = omega;
  out.mean = mean;
  out.fit = detail::fit_sine_uniform_finite(fitted, options.t0 + static_cast<double>(first) * dt,
                                            dt, omega, options.harmonics);
  out.amplitude = out.fit.amplitude;
  out.phase = out.fit.phase;
  out.first_sample = first;
  out.samples_used = fitted.size();
  return out;
}

OscillationFit local_strain(std::span<const double> layer_height, double omega,
                            const OscillationOptions& options) {
  return fit_oscillation(layer_height, omega, options, Normalisation::RelativeToMean);
}

OscillationFit wall_stress_oscillation(std::span<const double> wall_stress, double omega,
                                       const OscillationOptions& options) {
  return fit_oscillation(wall_stress, omega, options, Normalisation::DeviationFromMean);
}

ModeShape mode_shape(const Eigen::Ref<const Eigen::MatrixXd>& slab_heights,
                     std::span<const double> slab_y, double omega,
                     const OscillationOptions& options) {
  const auto slabs = static_cast<std::size_t>(slab_heights.cols());
  if (slabs != slab_y.size() || slabs == 0) {
    throw InputError(msg("The slab height matrix has ", slabs, " columns but ", slab_y.size(),
                         " slab centres were given; one column per slab is expected (and at "
                         "least one slab)."));
  }
  detail::require_finite(slab_y, "The slab centre height");
  ModeShape out;
  out.omega = omega;
  out.y.assign(slab_y.begin(), slab_y.end());
  // Column copies keep this correct for any stride the Ref may carry.
  for (std::size_t s = 0; s < slabs; ++s) {
    const Eigen::VectorXd col = slab_heights.col(static_cast<Eigen::Index>(s));
    OscillationFit f;
    try {
      f = local_strain(std::span<const double>(col.data(), static_cast<std::size_t>(col.size())),
                       omega, options);
    } catch (const InputError& e) {
      throw InputError(msg("Slab ", s, " (y = ", slab_y[s], " m): ", e.what()));
    }
    out.mean_height.push_back(f.mean);
    out.amplitude.push_back(f.amplitude);
    out.phase.push_back(f.phase);
  }
  std::size_t ref = 0;
  for (std::size_t s = 1; s < slabs; ++s) {
    if (out.amplitude[s] > out.amplitude[ref]) ref = s;
  }
  for (std::size_t s = 0; s < slabs; ++s) {
    const double sign = std::cos(out.phase[s] - out.phase[ref]) >= 0.0 ? 1.0 : -1.0;
    out.signed_amplitude.push_back(sign * out.amplitude[s]);
  }
  return out;
}

}  // namespace gs::analysis
