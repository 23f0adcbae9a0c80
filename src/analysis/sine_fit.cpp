#include "analysis/sine_fit.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

constexpr int kMaxHarmonics = 20;
constexpr int kMaxParams = 2 * kMaxHarmonics + 1;
constexpr std::size_t kReseed = 256;

/// e^{iωt_i} for arbitrary sample times.
class ScatteredPhase {
 public:
  ScatteredPhase(std::span<const double> t, double omega) : t_(t), omega_(omega) {}
  void reset() { i_ = 0; }
  std::complex<double> next() { return std::polar(1.0, omega_ * t_[i_++]); }

 private:
  std::span<const double> t_;
  double omega_;
  std::size_t i_ = 0;
};

/// e^{iω(t0 + i dt)} by rotation; the exact value is recomputed every kReseed samples so that
/// rounding cannot accumulate over long records.
class UniformPhase {
 public:
  UniformPhase(double t0, double dt, double omega)
      : t0_(t0), dt_(dt), omega_(omega), step_(std::polar(1.0, omega * dt)) {}
  void reset() { i_ = 0; }
  std::complex<double> next() {
    if (i_ % kReseed == 0) {
      z_ = std::polar(1.0, omega_ * (t0_ + static_cast<double>(i_) * dt_));
    } else {
      z_ *= step_;
    }
    ++i_;
    return z_;
  }

 private:
  double t0_, dt_, omega_;
  std::complex<double> step_;
  std::complex<double> z_{1.0, 0.0};
  std::size_t i_ = 0;
};

/// Basis {1, sin ωt, cos ωt, sin 2ωt, cos 2ωt, ...} from z = e^{iωt}. P is the parameter count
/// when known at compile time (the common H = 1 case), 0 otherwise.
template <int P>
inline void fill_basis(std::complex<double> z, int p, double* phi) {
  const int np = P > 0 ? P : p;
  phi[0] = 1.0;
  std::complex<double> zk = z;
  for (int j = 1; j < np; j += 2) {
    phi[j] = zk.imag();
    phi[j + 1] = zk.real();
    zk *= z;
  }
}

template <int P, class Phase>
SineFit fit_impl(std::span<const double> x, double omega, int harmonics, Phase phase) {
  const int p = P > 0 ? P : 2 * harmonics + 1;
  const std::size_t n = x.size();

  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);

  // Pass 1: normal equations G c = r on centred data (upper triangle only).
  std::array<double, kMaxParams * kMaxParams> g{};
  std::array<double, kMaxParams> r{};
  std::array<double, kMaxParams> phi{};
  phase.reset();
  for (std::size_t i = 0; i < n; ++i) {
    fill_basis<P>(phase.next(), p, phi.data());
    const double y = x[i] - mean;
    for (int a = 0; a < p; ++a) {
      r[a] += phi[a] * y;
      for (int b = a; b < p; ++b) g[a * kMaxParams + b] += phi[a] * phi[b];
    }
  }
  Eigen::MatrixXd gm(p, p);
  Eigen::VectorXd rv(p);
  const double inv_n = 1.0 / static_cast<double>(n);
  for (int a = 0; a < p; ++a) {
    rv(a) = r[a];
    for (int b = a; b < p; ++b) gm(a, b) = gm(b, a) = g[a * kMaxParams + b] * inv_n;
  }
  // Normalising G by n makes a well-sampled record give G ≈ diag(1, ½, ½, ...), so rcond is an
  // absolute measure of how well the samples separate the basis functions.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(gm);
  const double rcond = ldlt.rcond();
  if (ldlt.info() != Eigen::Success || !(rcond > 1e-10)) {
    throw InputError(msg("The ", n, " sample times cannot separate sin, cos and the offset at ω = ",
                         omega, " rad/s (reciprocal condition number ", rcond,
                         "); the record must cover a good fraction of a drive period with "
                         "distinct sample times."));
  }
  const Eigen::VectorXd c = ldlt.solve(rv * inv_n);

  // Pass 2: residuals computed directly rather than from Σx² − cᵀr, which loses all digits
  // when the fit is nearly exact.
  double rss = 0.0;
  double tss = 0.0;
  phase.reset();
  for (std::size_t i = 0; i < n; ++i) {
    fill_basis<P>(phase.next(), p, phi.data());
    double model = 0.0;
    for (int a = 0; a < p; ++a) model += c(a) * phi[a];
    const double y = x[i] - mean;
    rss += (y - model) * (y - model);
    tss += y * y;
  }

  SineFit out;
  out.omega = omega;
  out.samples = n;
  out.offset = mean + c(0);
  out.residual_rms = std::sqrt(rss * inv_n);
  out.variance_explained = tss > 0.0 ? 1.0 - rss / tss : 0.0;
  for (int k = 0; k < harmonics; ++k) {
    const double a = c(1 + 2 * k);
    const double b = c(2 + 2 * k);
    out.harmonic_amplitudes.push_back(std::hypot(a, b));
    out.harmonic_phases.push_back(std::atan2(b, a));
  }
  out.amplitude = out.harmonic_amplitudes[0];
  out.phase = out.harmonic_phases[0];

  // Covariance of (a_1, b_1) = s² G⁻¹ with s² = RSS/(n − p), propagated to A and φ linearly.
  const double s2 = rss / static_cast<double>(n - static_cast<std::size_t>(p));
  Eigen::MatrixXd ginv = ldlt.solve(Eigen::MatrixXd::Identity(p, p)) * inv_n;
  const double a = c(1), b = c(2), amp = out.amplitude;
  const double vaa = s2 * ginv(1, 1), vbb = s2 * ginv(2, 2), vab = s2 * ginv(1, 2);
  if (amp > 0.0) {
    out.amplitude_stderr =
        std::sqrt(std::max(0.0, (a * a * vaa + b * b * vbb + 2 * a * b * vab)) / (amp * amp));
    out.phase_stderr = std::sqrt(std::max(0.0, (b * b * vaa + a * a * vbb - 2 * a * b * vab)) /
                                 (amp * amp * amp * amp));
  } else {
    out.amplitude_stderr = std::sqrt(std::max(0.0, 0.5 * (vaa + vbb)));
    out.phase_stderr = std::numbers::pi;
  }
  return out;
}

void check_common(std::span<const double> x, double omega, int harmonics) {
  detail::require_positive(omega, "The fit angular frequency ω (rad/s)");
  if (harmonics < 1 || harmonics > kMaxHarmonics) {
    throw InputError(msg("The number of harmonics to fit is ", harmonics, "; between 1 and ",
                         kMaxHarmonics, " was expected."));
  }
  detail::require_min_size(x, static_cast<std::size_t>(2 * harmonics + 2), "The signal to fit",
                           "to fit offset, sine and cosine terms with a residual to spare");
  detail::require_finite(x, "The signal to fit");
}

}  // namespace

SineFit fit_sine(std::span<const double> t, std::span<const double> x, double omega,
                 int harmonics) {
  check_common(x, omega, harmonics);
  detail::require_same_size(t, "The sample-time array", x, "the signal");
  detail::require_finite(t, "The sample-time array");
  if (harmonics == 1) return fit_impl<3>(x, omega, 1, ScatteredPhase(t, omega));
  return fit_impl<0>(x, omega, harmonics, ScatteredPhase(t, omega));
}

SineFit fit_sine_uniform(std::span<const double> x, double t0, double dt, double omega,
                         int harmonics) {
  check_common(x, omega, harmonics);
  detail::require_finite(t0, "The time of the first sample t0 (s)");
  detail::require_positive(dt, "The sampling interval dt (s)");
  if (static_cast<double>(harmonics) * omega * dt >= std::numbers::pi) {
    throw InputError(msg("Harmonic ", harmonics, " of ω = ", omega,
                         " rad/s sampled every dt = ", dt,
                         " s lies at or above the Nyquist frequency π/dt = ", std::numbers::pi / dt,
                         " rad/s; fit fewer harmonics or sample faster."));
  }
  if (harmonics == 1) return fit_impl<3>(x, omega, 1, UniformPhase(t0, dt, omega));
  return fit_impl<0>(x, omega, harmonics, UniformPhase(t0, dt, omega));
}

}  // namespace gs::analysis
