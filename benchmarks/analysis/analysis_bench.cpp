// Re-analysing a full paper-sized sweep must take well under a second, so that the workflow
// engine can recompute analysis alone when only an analysis parameter changes.
//
// The sweep: ω from 6.2e3 rad/s in steps of 1.9e2 rad/s to 6.2e5 rad/s (3231 frequencies), each
// with a probing-layer height series over the last N' = 60 periods at 50 samples per period.
// The series are generated once, outside the timed region.
//
//   bench_analysis --benchmark_filter=ReanalyseSweep

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analysis/hertz_scaling.hpp"
#include "analysis/local_strain.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/peaks.hpp"
#include "analysis/softening.hpp"
#include "analysis/spectrum.hpp"
#include "core/rng.hpp"

namespace {

using namespace gs::analysis;
constexpr double kPi = std::numbers::pi;
constexpr int kSpp = 50;
constexpr int kPeriods = 60;

double response(double w, double w0, double q) {
  const double a = w0 * w0 - w * w, b = w * w0 / q;
  return w0 * w0 / std::sqrt(a * a + b * b);
}

/// Two low modes below 2.5e5 rad/s and one above; ε_local = ε_drive · |H(ω)|.
double transfer(double w, double soften) {
  return 0.3 * response(w, 6.1e4 * soften, 20) + 0.2 * response(w, 1.47e5 * soften, 25) +
         0.1 * response(w, 3.2e5 * soften, 30);
}

struct Sweep {
  std::vector<double> omega;
  std::vector<std::vector<double>> height;  // one series of kPeriods·kSpp samples per ω
  double drive_strain = 4e-6;
};

const Sweep& paper_sweep() {
  static const Sweep sweep = [] {
    Sweep s;
    gs::CounterRng rng(2024, 0);
    for (double w = 6.2e3; w <= 6.2e5 + 1.0; w += 1.9e2) s.omega.push_back(w);
    const double l0 = 2.4e-3;
    for (double w : s.omega) {
      const double eps = s.drive_strain * transfer(w, 1.0);
      const double dt = 2 * kPi / (w * kSpp);
      std::vector<double> l(kPeriods * kSpp);
      for (int i = 0; i < kPeriods * kSpp; ++i) {
        const double t = i * dt;
        const double drift = -1e-5 * (1.0 - std::exp(-t * w / (2 * kPi * 40.0)));
        const double noise = 1e-8 * (rng.next() - 0.5);
        l[i] = l0 * (1.0 + drift + eps * std::sin(w * t + 0.3) + noise);
      }
      s.height.push_back(std::move(l));
    }
    return s;
  }();
  return sweep;
}

void BM_LocalStrainOneFrequency(benchmark::State& state) {
  const Sweep& s = paper_sweep();
  for (auto _ : state) {
    benchmark::DoNotOptimize(local_strain(s.height[1000], s.omega[1000]));
  }
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(kPeriods * kSpp),
                                                   benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LocalStrainOneFrequency);

/// The headline figure: every frequency's local strain sine fit, the spectrum, and its peaks.
void BM_ReanalyseSweep(benchmark::State& state) {
  const Sweep& s = paper_sweep();
  OscillationOptions o;
  o.harmonics = static_cast<int>(state.range(0));
  PeakOptions po;
  po.omega_max = 2.5e5;
  std::size_t peaks = 0;
  for (auto _ : state) {
    std::vector<SweepPoint> pts(s.omega.size());
    for (std::size_t i = 0; i < s.omega.size(); ++i) {
      const OscillationFit f = local_strain(s.height[i], s.omega[i], o);
      pts[i].omega = s.omega[i];
      pts[i].local_strain = f.amplitude;
      pts[i].phase = f.phase;
      pts[i].drive_strain = s.drive_strain;
    }
    const Spectrum sp = build_spectrum(pts);
    const PeakSearch ps = find_peaks(sp, po);
    peaks = ps.peaks.size();
    benchmark::DoNotOptimize(ps);
  }
  state.counters["frequencies"] = static_cast<double>(s.omega.size());
  state.counters["peaks"] = static_cast<double>(peaks);
  state.counters["samples/s"] =
      benchmark::Counter(static_cast<double>(s.omega.size() * kPeriods * kSpp),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReanalyseSweep)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

/// Downstream of the spectra: peaks for 8 drive amplitudes at 5 stresses, mode tracking,
/// softening onset per mode and the Hertz collapse of the first mode.
void BM_AmplitudeSeriesChain(benchmark::State& state) {
  const std::vector<double> stresses = {1e4, 3.5e4, 1.2e5, 4.2e5, 1.438e6};
  std::vector<double> omega;
  for (double w = 6.2e3; w <= 6.2e5 + 1.0; w += 1.9e2) omega.push_back(w);
  std::vector<std::vector<std::vector<double>>> spectra;  // [stress][amplitude][ω]
  std::vector<double> drives;
  for (int a = 0; a < 8; ++a) drives.push_back(1e-6 * std::pow(3.0, a));
  for (double s : stresses) {
    const double ws = std::pow(s / 1e5, 1.0 / 6.0);
    std::vector<std::vector<double>> per_amp;
    for (double d : drives) {
      const double u = d / std::pow(s / 1e5, 2.0 / 3.0);
      const double soften = ws / std::pow(1.0 + (u / 5e-5) * (u / 5e-5), 0.02);
      std::vector<double> y;
      for (double w : omega) y.push_back(d * transfer(w, soften));
      per_amp.push_back(std::move(y));
    }
    spectra.push_back(std::move(per_amp));
  }
  PeakOptions po;
  po.omega_max = 2.5e5;
  for (auto _ : state) {
    std::vector<ResonanceCurve> curves;
    for (std::size_t k = 0; k < stresses.size(); ++k) {
      std::vector<AmplitudeStep> steps;
      for (std::size_t a = 0; a < drives.size(); ++a) {
        steps.push_back({drives[a], find_peaks(omega, spectra[k][a], po).peaks});
      }
      const ModeTracking t = track_modes(steps);
      for (const TrackedMode& m : t.modes) {
        if (m.omega.size() > 3)
          benchmark::DoNotOptimize(softening_onset(m, StrainAxis::LocalStrain));
      }
      curves.push_back({stresses[k], t.modes[0].peak_height, t.modes[0].omega});
    }
    benchmark::DoNotOptimize(collapse_hertz(curves));
  }
}
BENCHMARK(BM_AmplitudeSeriesChain)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
