#include "analysis/sine_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "analysis/checks.hpp"
#include "core/error.hpp"

namespace gs::analysis {
namespace {

constexpr int kMaxHarmonics = 20;
constexpr int kMaxParams = 2 * kMaxHarmonics + 1;
constexpr std::size_t kReseed = 1024;
constexpr std::size_t kChains = 8;

/// A unit phasor e^{iθ} as (cos θ, sin θ). Plain doubles rather than std::complex, whose
/// multiplication carries NaN/infinity recovery code that costs more than the fit itself here.
struct Phasor {
  double c = 1.0, s = 0.0;
  Phasor operator*(const Phasor& o) const { return {c * o.c - s * o.s, s * o.c + c * o.s}; }
  static Phasor at(double theta) { return {std::cos(theta), std::sin(theta)}; }
};

/// cos ωt_i and sin ωt_i, tabulated once and read by both passes of the fit. Left
/// uninitialised on allocation: zero-filling buffers that are overwritten at once costs a
/// noticeable share of a sweep.
struct PhasorTable {
  explicit PhasorTable(std::size_t n)
      : c_buf(std::make_unique_for_overwrite<double[]>(n)),
        s_buf(std::make_unique_for_overwrite<double[]>(n)),
        c(c_buf.get()),
        s(s_buf.get()) {}
  std::unique_ptr<double[]> c_buf, s_buf;
  double* c;
  double* s;
};

PhasorTable scattered_phasors(std::span<const double> t, double omega) {
  PhasorTable p(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    p.c[i] = std::cos(omega * t[i]);
    p.s[i] = std::sin(omega * t[i]);
  }
  return p;
}

/// t_i = t0 + i·dt by rotation instead of trig per sample. A single rotation chain is bound by
/// the latency of its multiply-adds, so kChains interleaved chains advance by (ω dt)·kChains.
/// Every kReseed samples the chains restart from an exact value, so the rounding of the
/// rotations (≈1e-16 per step) cannot grow beyond ~1e-14.
PhasorTable uniform_phasors(std::size_t n, double t0, double dt, double omega) {
  PhasorTable p(n);
  const Phasor step = Phasor::at(omega * dt * static_cast<double>(kChains));
  std::array<Phasor, kChains> offset;  // e^{iωk dt}, k < kChains
  for (std::size_t k = 0; k < kChains; ++k)
    offset[k] = Phasor::at(omega * dt * static_cast<double>(k));
  for (std::size_t b = 0; b < n; b += kReseed) {
    const std::size_t e = std::min(n, b + kReseed);
    const Phasor start = Phasor::at(omega * (t0 + static_cast<double>(b) * dt));
    std::array<Phasor, kChains> z;
    for (std::size_t k = 0; k < kChains; ++k) z[k] = start * offset[k];
    std::size_t i = b;
    for (; i + kChains <= e; i += kChains) {
      for (std::size_t k = 0; k < kChains; ++k) {
        p.c[i + k] = z[k].c;
        p.s[i + k] = z[k].s;
        z[k] = z[k] * step;
      }
    }
    for (std::size_t k = 0; i < e; ++i, ++k) {
      p.c[i] = z[k].c;
      p.s[i] = z[k].s;
    }
  }
  return p;
}

/// Basis {1, sin ωt, cos ωt, sin 2ωt, cos 2ωt, ...} at one sample.
inline void fill_basis(double c, double s, int p, double* phi) {
  phi[0] = 1.0;
  const Phasor z{c, s};
  Phasor zk = z;
  for (int j = 1; j < p; j += 2) {
    phi[j] = zk.s;
    phi[j + 1] = zk.c;
    zk = zk * z;
  }
}

/// Sums of the normal equations (upper triangle of G, row-major in a p×p block, and r) over
/// samples [begin, end), one sample at a time.
void accumulate_scalar(std::span<const double> x, const PhasorTable& ph, double mean, int p,
                       std::size_t begin, std::size_t end, double* g, double* r) {
  std::array<double, kMaxParams> phi{};
  for (std::size_t i = begin; i < end; ++i) {
    fill_basis(ph.c[i], ph.s[i], p, phi.data());
    const double y = x[i] - mean;
    for (int a = 0; a < p; ++a) {
      r[a] += phi[a] * y;
      for (int b = a; b < p; ++b) g[a * p + b] += phi[a] * phi[b];
    }
  }
}

/// Σ (y − model)² and Σ y² over samples [begin, end).
void residuals_scalar(std::span<const double> x, const PhasorTable& ph, double mean,
                      const Eigen::VectorXd& coef, std::size_t begin, std::size_t end, double& rss,
                      double& tss) {
  const int p = static_cast<int>(coef.size());
  std::array<double, kMaxParams> phi{};
  for (std::size_t i = begin; i < end; ++i) {
    fill_basis(ph.c[i], ph.s[i], p, phi.data());
    double model = 0.0;
    for (int a = 0; a < p; ++a) model += coef(a) * phi[a];
    const double y = x[i] - mean;
    rss += (y - model) * (y - model);
    tss += y * y;
  }
}

using Lane = Eigen::Array<double, 4, 1>;

/// The same sums four samples at a time with a compile-time parameter count P. Separate lane
/// accumulators break the add-latency chains of a single running sum and map onto SIMD
/// registers; this is what makes a 3231-frequency sweep take milliseconds.
template <int P>
std::size_t accumulate_lanes(std::span<const double> x, const PhasorTable& ph, double mean,
                             double* g, double* r) {
  constexpr int H = (P - 1) / 2;
  std::array<Lane, P * P> gl;
  std::array<Lane, P> rl;
  for (auto& v : gl) v.setZero();
  for (auto& v : rl) v.setZero();
  const std::size_t n4 = x.size() / 4 * 4;
  std::array<Lane, P> phi;
  for (std::size_t i = 0; i < n4; i += 4) {
    const Lane c = Eigen::Map<const Lane>(ph.c + i);
    const Lane s = Eigen::Map<const Lane>(ph.s + i);
    const Lane y = Eigen::Map<const Lane>(x.data() + i) - mean;
    phi[0].setOnes();
    Lane ck = c, sk = s;
    for (int k = 0; k < H; ++k) {
      phi[1 + 2 * k] = sk;
      phi[2 + 2 * k] = ck;
      const Lane cn = ck * c - sk * s;
      sk = sk * c + ck * s;
      ck = cn;
    }
    for (int a = 0; a < P; ++a) {
      rl[a] += phi[a] * y;
      for (int b = a; b < P; ++b) gl[a * P + b] += phi[a] * phi[b];
    }
  }
  for (int a = 0; a < P; ++a) {
    r[a] += rl[a].sum();
    for (int b = a; b < P; ++b) g[a * P + b] += gl[a * P + b].sum();
  }
  return n4;
}

template <int P>
std::size_t residuals_lanes(std::span<const double> x, const PhasorTable& ph, double mean,
                            const Eigen::VectorXd& coef, double& rss, double& tss) {
  constexpr int H = (P - 1) / 2;
  Lane rl = Lane::Zero(), tl = Lane::Zero();
  const std::size_t n4 = x.size() / 4 * 4;
  for (std::size_t i = 0; i < n4; i += 4) {
    const Lane c = Eigen::Map<const Lane>(ph.c + i);
    const Lane s = Eigen::Map<const Lane>(ph.s + i);
    const Lane y = Eigen::Map<const Lane>(x.data() + i) - mean;
    Lane model = Lane::Constant(coef(0));
    Lane ck = c, sk = s;
    for (int k = 0; k < H; ++k) {
      model += coef(1 + 2 * k) * sk + coef(2 + 2 * k) * ck;
      const Lane cn = ck * c - sk * s;
      sk = sk * c + ck * s;
      ck = cn;
    }
    rl += (y - model) * (y - model);
    tl += y * y;
  }
  rss += rl.sum();
  tss += tl.sum();
  return n4;
}

template <int P>
SineFit fit_impl(std::span<const double> x, const PhasorTable& ph, double omega, int harmonics) {
  const int p = P > 0 ? P : 2 * harmonics + 1;
  const std::size_t n = x.size();

  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);

  // Pass 1: normal equations G c = r on centred data (upper triangle only).
  std::vector<double> g(static_cast<std::size_t>(p * p), 0.0);
  std::vector<double> r(static_cast<std::size_t>(p), 0.0);
  std::size_t done = 0;
  if constexpr (P > 0) done = accumulate_lanes<P>(x, ph, mean, g.data(), r.data());
  accumulate_scalar(x, ph, mean, p, done, n, g.data(), r.data());
  Eigen::MatrixXd gm(p, p);
  Eigen::VectorXd rv(p);
  const double inv_n = 1.0 / static_cast<double>(n);
  for (int a = 0; a < p; ++a) {
    rv(a) = r[a];
    for (int b = a; b < p; ++b) gm(a, b) = gm(b, a) = g[a * p + b] * inv_n;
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
  done = 0;
  if constexpr (P > 0) done = residuals_lanes<P>(x, ph, mean, c, rss, tss);
  residuals_scalar(x, ph, mean, c, done, n, rss, tss);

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

/// Compile-time parameter counts for the usual 1–4 harmonics let the compiler unroll the
/// normal-equation accumulation; more harmonics take the run-time loop.
SineFit dispatch(std::span<const double> x, const PhasorTable& ph, double omega, int harmonics) {
  switch (harmonics) {
    case 1:
      return fit_impl<3>(x, ph, omega, 1);
    case 2:
      return fit_impl<5>(x, ph, omega, 2);
    case 3:
      return fit_impl<7>(x, ph, omega, 3);
    case 4:
      return fit_impl<9>(x, ph, omega, 4);
    default:
      return fit_impl<0>(x, ph, omega, harmonics);
  }
}

void check_scalars(std::span<const double> x, double omega, int harmonics) {
  detail::require_positive(omega, "The fit angular frequency ω (rad/s)");
  if (harmonics < 1 || harmonics > kMaxHarmonics) {
    throw InputError(msg("The number of harmonics to fit is ", harmonics, "; between 1 and ",
                         kMaxHarmonics, " was expected."));
  }
  detail::require_min_size(x, static_cast<std::size_t>(2 * harmonics + 2), "The signal to fit",
                           "to fit offset, sine and cosine terms with a residual to spare");
}

void check_uniform(std::span<const double> x, double t0, double dt, double omega, int harmonics) {
  check_scalars(x, omega, harmonics);
  detail::require_finite(t0, "The time of the first sample t0 (s)");
  detail::require_positive(dt, "The sampling interval dt (s)");
  if (static_cast<double>(harmonics) * omega * dt >= std::numbers::pi) {
    throw InputError(msg("Harmonic ", harmonics, " of ω = ", omega,
                         " rad/s sampled every dt = ", dt,
                         " s lies at or above the Nyquist frequency π/dt = ", std::numbers::pi / dt,
                         " rad/s; fit fewer harmonics or sample faster."));
  }
}

}  // namespace

SineFit fit_sine(std::span<const double> t, std::span<const double> x, double omega,
                 int harmonics) {
  check_scalars(x, omega, harmonics);
  detail::require_finite(x, "The signal to fit");
  detail::require_same_size(t, "The sample-time array", x, "the signal");
  detail::require_finite(t, "The sample-time array");
  return dispatch(x, scattered_phasors(t, omega), omega, harmonics);
}

SineFit fit_sine_uniform(std::span<const double> x, double t0, double dt, double omega,
                         int harmonics) {
  check_uniform(x, t0, dt, omega, harmonics);
  detail::require_finite(x, "The signal to fit");
  return dispatch(x, uniform_phasors(x.size(), t0, dt, omega), omega, harmonics);
}

SineFit detail::fit_sine_uniform_finite(std::span<const double> x, double t0, double dt,
                                        double omega, int harmonics) {
  check_uniform(x, t0, dt, omega, harmonics);
  return dispatch(x, uniform_phasors(x.size(), t0, dt, omega), omega, harmonics);
}

}  // namespace gs::analysis
