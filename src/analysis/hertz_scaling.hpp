#pragma once
// Hertzian scaling collapse of resonance-versus-strain curves measured at several stresses.
//
// Paper, "Resonance, Hertzian scaling and softening": "If our samples were to follow the
// mean-field approach based on the Hertzian contact, the resonance ω would scale as σ^(1/6) and
// the strain ε as σ^(2/3). We apply this scaling and report the data on Fig. 4(b), where we
// observe that resonances collapse onto primary curves". This module turns "collapse" into a
// number.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gs::analysis {

/// One mode's resonance frequency against strain at one confining stress.
struct ResonanceCurve {
  double stress = 0.0;         ///< σ, Pa
  std::vector<double> strain;  ///< ε (local or drive), > 0
  std::vector<double> omega;   ///< resonance frequency, rad/s
};

struct HertzScalingOptions {
  double omega_exponent = 1.0 / 6.0;   ///< α in ω̃ = ω (σ_ref/σ)^α
  double strain_exponent = 2.0 / 3.0;  ///< β in ε̃ = ε (σ_ref/σ)^β
  double reference_stress = 1e5;       ///< σ_ref, Pa: only sets the units of the master curve
  std::size_t master_points = 64;      ///< log-spaced points of the returned master curve
  std::size_t min_overlap_points = 3;  ///< fewer overlapping points than this: no spread
};

struct HertzCollapse {
  /// Leave-one-out RMS spread of ln ω̃ about the other curves (see collapse_hertz): roughly the
  /// relative RMS scatter of the scaled curves about the master curve.
  double spread_scaled = 0.0;
  std::size_t overlap_points_scaled = 0;
  /// The same with α = β = 0; empty if the unscaled curves overlap in strain too little.
  std::optional<double> spread_unscaled;
  std::size_t overlap_points_unscaled = 0;
  /// spread_scaled / spread_unscaled: ≈ 0 for a perfect collapse, ≈ 1 when scaling does not
  /// help, > 1 when it makes matters worse. Empty when spread_unscaled is.
  std::optional<double> quality;
  std::string note;                    ///< why quality is empty, when it is
  std::vector<ResonanceCurve> scaled;  ///< the input curves after scaling, sorted by strain
  /// Master curve: at log-spaced ε̃ over the scaled range, exp(mean ln ω̃) of the curves that
  /// cover that ε̃ (linear interpolation in ln–ln), and how many do (NaN where none does).
  std::vector<double> master_strain;
  std::vector<double> master_omega;
  std::vector<double> master_count;
};

/// Scales each curve, ω̃ = ω (σ_ref/σ)^α, ε̃ = ε (σ_ref/σ)^β, and measures the collapse.
///
/// Spread: for each point p of curve c, the master value m_p is the mean of ln ω̃ of every other
/// curve whose ε̃ range contains ε̃_p, interpolated linearly in (ln ε̃, ln ω̃); points no other
/// curve covers are skipped. spread = sqrt(mean_p (ln ω̃_p − m_p)²). Leaving the point's own curve
/// out makes an exact collapse give 0 up to interpolation error. Throws gs::InputError for fewer
/// than 2 curves, a curve with fewer than 2 points, mismatched lengths, non-finite or
/// non-positive values, repeated strains within a curve, or scaled curves that overlap in fewer
/// than min_overlap_points points.
HertzCollapse collapse_hertz(std::span<const ResonanceCurve> curves,
                             const HertzScalingOptions& options = {});

}  // namespace gs::analysis
