#pragma once
// Quasi-static elastic moduli from a compression cycle and a shear cycle.
//
// Paper, "Tests under quasistatic compression and shear": "σ_yy = 3Y(1−ν)/(1+ν) ε_yy" (eq. 6),
// "σ_yx = 2G ε_yx" (eq. 7) with "ε_yx = (x_lid − x_lid^0)/l_y^0"; "Equations (6) and (7) constitute
// a system of two equations with two unknowns: the Young's Modulus Y and Poisson ratio ν ... The
// bulk and shear moduli are given by K = Y/3(1−2ν) and G = Y/2(1+ν). The moduli were determined
// using the full cycle, with negligible hysteresis observed during the loading-unloading."

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

namespace gs::analysis {

/// A recorded stress–strain cycle. Stress and strain must use the same sign convention
/// (e.g. both positive in compression), so that the slope is positive.
struct StressStrainCycle {
  std::span<const double> strain;  ///< ε_yy or ε_yx
  std::span<const double> stress;  ///< σ_yy or σ_yx, Pa
};

struct CycleFit {
  double slope = 0.0;         ///< least-squares dσ/dε over the full cycle, Pa
  double intercept = 0.0;     ///< Pa
  double slope_stderr = 0.0;  ///< 1σ of the slope, Pa
  double r_squared = 0.0;
  /// Slopes on the samples where ε rises and where it falls (loading/unloading branches);
  /// empty if a branch has fewer than 2 samples.
  std::optional<double> slope_strain_rising;
  std::optional<double> slope_strain_falling;
  /// |∮ σ dε| by the trapezoid rule, the path closed from the last sample to the first: the
  /// energy dissipated per unit volume per cycle, J/m³. Exactly 0 for a linear elastic path.
  double loop_area = 0.0;
  /// loop_area / (Δσ_pp · Δε_pp): the fraction of the cycle's bounding box the loop encloses.
  double hysteresis_ratio = 0.0;
  std::size_t samples = 0;
};

/// Straight-line least squares σ = slope·ε + intercept plus the hysteresis measures. Throws
/// gs::InputError for fewer than 3 samples, mismatched or non-finite arrays, or no strain range.
CycleFit fit_cycle(const StressStrainCycle& cycle);

/// Which relation links the compression slope to Y and ν.
enum class CompressionRelation {
  /// The paper's eq. (6) as printed: σ_yy = 3Y(1−ν)/(1+ν) ε_yy. Then with the shear slope
  /// G from the shear reading and Y = 2G(1+ν): ν = 1 − M/(6G) (M the compression slope).
  PaperAsWritten,
  /// Textbook uniaxial strain (lateral strain held zero, as with periodic x and z):
  /// σ_yy = (K + 4G/3) ε_yy = Y(1−ν)/((1+ν)(1−2ν)) ε_yy. With r = M/G: ν = (r − 2)/(2(r − 1)),
  /// Y = 2G(1+ν). Eq. (6) equals this with K written in place of Y: 3K(1−ν)/(1+ν) = K + 4G/3.
  UniaxialStrain,
};

/// Which relation links the shear slope S = dσ_yx/d(Δx/l_y) to G.
enum class ShearRelation {
  /// Δx/l_y is the engineering shear strain γ (twice the tensor strain), so σ_yx = G γ and
  /// G = S: the physical reading.
  EngineeringStrain,
  /// The paper's eq. (7) as printed, σ_yx = 2G ε_yx with ε_yx = Δx/l_y: G = S/2, half the
  /// physical value (its exponent against σ is unaffected).
  PaperAsWritten,
};

/// The relations' names, as workflows and results spell them: "paper_as_written",
/// "uniaxial_strain", "engineering_strain".
std::string_view to_string(CompressionRelation relation);
std::string_view to_string(ShearRelation relation);

struct ElasticModuli {
  CompressionRelation relation = CompressionRelation::PaperAsWritten;
  ShearRelation shear_relation = ShearRelation::EngineeringStrain;
  CycleFit compression;        ///< slope M = dσ_yy/dε_yy
  CycleFit shear;              ///< slope S = dσ_yx/d(Δx/l_y): G or 2G, see ShearRelation
  double young = 0.0;          ///< Y, Pa
  double poisson = 0.0;        ///< ν
  double bulk = 0.0;           ///< K = Y/(3(1 − 2ν)), Pa
  double shear_modulus = 0.0;  ///< G = Y/(2(1 + ν)), Pa
};

/// Fits both cycles and solves for Y and ν with the chosen relation. Throws gs::InputError,
/// naming ν and both slopes, when a slope is not positive or the solution has ν outside
/// (−1, 0.5), where K or G would be negative or infinite.
ElasticModuli elastic_moduli(const StressStrainCycle& compression, const StressStrainCycle& shear,
                             CompressionRelation relation = CompressionRelation::PaperAsWritten,
                             ShearRelation shear_relation = ShearRelation::EngineeringStrain);

}  // namespace gs::analysis
