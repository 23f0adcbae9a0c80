#include "analysis/moduli.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "analysis/checks.hpp"
#include "analysis/line_fit.hpp"
#include "core/error.hpp"

namespace gs::analysis {

std::string_view to_string(CompressionRelation relation) {
  return relation == CompressionRelation::PaperAsWritten ? "paper_as_written" : "uniaxial_strain";
}

std::string_view to_string(ShearRelation relation) {
  return relation == ShearRelation::PaperAsWritten ? "paper_as_written" : "engineering_strain";
}

CycleFit fit_cycle(const StressStrainCycle& cycle) {
  detail::require_same_size(cycle.strain, "The cycle's strain array", cycle.stress,
                            "its stress array");
  detail::require_min_size(cycle.strain, 3, "The stress-strain cycle",
                           "to fit a slope with an error estimate");
  detail::require_finite(cycle.strain, "The cycle's strain");
  detail::require_finite(cycle.stress, "The cycle's stress");
  const auto [emin, emax] = std::minmax_element(cycle.strain.begin(), cycle.strain.end());
  const auto line = fit_line(cycle.strain, cycle.stress);
  if (!line || *emin == *emax) {
    throw InputError(msg("The cycle's strain is constant (", cycle.strain[0],
                         "); a strain range is needed to measure a modulus."));
  }
  CycleFit out;
  out.samples = cycle.strain.size();
  out.slope = line->slope;
  out.intercept = line->intercept;
  out.slope_stderr = std::sqrt(line->slope_variance);
  out.r_squared = line->r_squared;

  // A sample belongs to the branch of the strain step that leads into it.
  std::vector<std::size_t> rising, falling;
  const std::size_t n = cycle.strain.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double d = cycle.strain[i] - cycle.strain[i - 1];
    auto& branch = d > 0 ? rising : falling;
    if (d == 0.0) continue;
    if (branch.empty() || branch.back() != i - 1) branch.push_back(i - 1);
    branch.push_back(i);
  }
  if (const auto l = fit_line(cycle.strain, cycle.stress, &rising))
    out.slope_strain_rising = l->slope;
  if (const auto l = fit_line(cycle.strain, cycle.stress, &falling)) {
    out.slope_strain_falling = l->slope;
  }

  // ∮ of a constant vanishes; subtracting the mean stress first keeps a confining stress of
  // 1e5–1e6 Pa from swamping a loop of a few pascals in rounding.
  double mean_stress = 0.0;
  for (double s : cycle.stress) mean_stress += s;
  mean_stress /= static_cast<double>(n);
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    area += 0.5 * ((cycle.stress[i] - mean_stress) + (cycle.stress[j] - mean_stress)) *
            (cycle.strain[j] - cycle.strain[i]);
  }
  out.loop_area = std::abs(area);
  const auto [smin, smax] = std::minmax_element(cycle.stress.begin(), cycle.stress.end());
  const double box = (*emax - *emin) * (*smax - *smin);
  out.hysteresis_ratio = box > 0.0 ? out.loop_area / box : 0.0;
  return out;
}

ElasticModuli elastic_moduli(const StressStrainCycle& compression, const StressStrainCycle& shear,
                             CompressionRelation relation, ShearRelation shear_relation) {
  ElasticModuli out;
  out.relation = relation;
  out.shear_relation = shear_relation;
  out.compression = fit_cycle(compression);
  out.shear = fit_cycle(shear);
  const double m = out.compression.slope;
  const double s = out.shear.slope;
  if (!(m > 0.0) || !(s > 0.0)) {
    throw InputError(msg("The compression slope dσ_yy/dε_yy = ", m,
                         " Pa and shear slope dσ_yx/dε_yx = ", s,
                         " Pa must both be positive; check that stress and strain share a sign "
                         "convention."));
  }
  const double g = shear_relation == ShearRelation::EngineeringStrain ? s : 0.5 * s;
  double nu = 0.0;
  if (relation == CompressionRelation::PaperAsWritten) {
    // Eq. (6) with Y = 2G(1 + ν): M = 6G(1 − ν), whatever the shear reading gave for G.
    nu = 1.0 - m / (6.0 * g);
  } else {
    const double r = m / g;
    // r ≤ 4/3 maps to ν ≤ −1 or ν > 1; r = 1 has no solution at all.
    nu = r == 1.0 ? -std::numeric_limits<double>::infinity() : (r - 2.0) / (2.0 * (r - 1.0));
  }
  if (!(nu > -1.0 && nu < 0.5)) {
    throw InputError(msg("The cycles give a Poisson ratio ν = ", nu, " (compression slope ", m,
                         " Pa, shear slope ", s,
                         " Pa), outside the physical range (−1, 0.5) "
                         "where K and G are positive; the data are not an isotropic elastic "
                         "response under the chosen relation."));
  }
  out.poisson = nu;
  out.young = 2.0 * g * (1.0 + nu);
  out.shear_modulus = g;
  out.bulk = out.young / (3.0 * (1.0 - 2.0 * nu));
  return out;
}

}  // namespace gs::analysis
