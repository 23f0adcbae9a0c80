#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/moduli.hpp"
#include "core/error.hpp"
#include "synthetic.hpp"

namespace gs::analysis {
namespace {

using testing::Gaussian;
using testing::kPi;

// The paper's protocol: strain 0 → −a over Δt, −a → +a over 2Δt, +a → 0 over Δt.
std::vector<double> protocol_strain(double a, int n_quarter) {
  std::vector<double> e;
  for (int i = 0; i < n_quarter; ++i) e.push_back(-a * i / n_quarter);
  for (int i = 0; i < 2 * n_quarter; ++i) e.push_back(-a + 2 * a * i / (2 * n_quarter));
  for (int i = 0; i <= n_quarter; ++i) e.push_back(a - a * i / n_quarter);
  return e;
}

struct Solid {
  double young, poisson;
  double g() const { return young / (2 * (1 + poisson)); }
  double k() const { return young / (3 * (1 - 2 * poisson)); }
  // Textbook uniaxial-strain (P-wave) modulus, written independently via λ + 2μ.
  double p_wave() const {
    const double lambda = young * poisson / ((1 + poisson) * (1 - 2 * poisson));
    return lambda + 2 * g();
  }
  double paper_compression() const { return 3 * young * (1 - poisson) / (1 + poisson); }
};

std::vector<double> line(const std::vector<double>& e, double slope, double offset) {
  std::vector<double> s;
  for (double x : e) s.push_back(offset + slope * x);
  return s;
}

TEST(Moduli, LinearElasticSolidUnderUniaxialStrain) {
  const Solid solid{2.1e8, 0.22};
  const auto e = protocol_strain(1e-6, 100);
  const auto sc = line(e, solid.p_wave(), 6.95e5);
  const auto ss = line(e, 2 * solid.g(), 0.0);
  const ElasticModuli m = elastic_moduli({e, sc}, {e, ss}, CompressionRelation::UniaxialStrain,
                                         ShearRelation::PaperAsWritten);
  EXPECT_NEAR(m.young, solid.young, 1e-9 * solid.young);
  EXPECT_NEAR(m.poisson, solid.poisson, 1e-9);
  EXPECT_NEAR(m.bulk, solid.k(), 1e-9 * solid.k());
  EXPECT_NEAR(m.shear_modulus, solid.g(), 1e-9 * solid.g());
  // The identity the relation rests on: K + 4G/3 = λ + 2μ.
  EXPECT_NEAR(solid.k() + 4 * solid.g() / 3, solid.p_wave(), 1e-9 * solid.p_wave());
  const double box = solid.p_wave() * 2e-6 * 2e-6;  // Δσ_pp · Δε_pp
  EXPECT_LT(m.compression.loop_area, 1e-12 * box);
  EXPECT_NEAR(m.compression.hysteresis_ratio, 0.0, 1e-9);
  EXPECT_NEAR(*m.compression.slope_strain_rising, solid.p_wave(), 1e-9 * solid.p_wave());
  EXPECT_NEAR(*m.compression.slope_strain_falling, solid.p_wave(), 1e-9 * solid.p_wave());
  EXPECT_NEAR(m.compression.r_squared, 1.0, 1e-12);
}

TEST(Moduli, ShearSlopeIsGForTheEngineeringStrainAndTwiceGAsPrinted) {
  // Simple shear of an isotropic solid: the top moves by dx over a height l_y, so that
  // gamma = dx / l_y is the engineering strain and sigma_yx = G gamma (the tensor strain is
  // gamma / 2). A cycle recorded as the paper does, eps_yx = dx / l_y, has slope G.
  const Solid solid{2.1e8, 0.22};
  const double l_y = 1e-2;
  std::vector<double> dx, shear_strain;
  for (double x : protocol_strain(1e-8, 100)) {
    dx.push_back(x);
    shear_strain.push_back(x / l_y);
  }
  std::vector<double> sigma_yx;
  for (double gamma : shear_strain) sigma_yx.push_back(solid.g() * gamma);
  const auto e = protocol_strain(1e-6, 100);
  const auto sc = line(e, solid.p_wave(), 6.95e5);
  const ElasticModuli physical =
      elastic_moduli({e, sc}, {shear_strain, sigma_yx}, CompressionRelation::UniaxialStrain);
  EXPECT_EQ(physical.shear_relation, ShearRelation::EngineeringStrain);
  EXPECT_NEAR(physical.shear_modulus, solid.g(), 1e-9 * solid.g());
  EXPECT_NEAR(physical.bulk, solid.k(), 1e-9 * solid.k());
  EXPECT_NEAR(physical.poisson, solid.poisson, 1e-9);
  // The printed reading halves G; with the same P-wave modulus K = M - 4G/3 then rises.
  const ElasticModuli printed =
      elastic_moduli({e, sc}, {shear_strain, sigma_yx}, CompressionRelation::UniaxialStrain,
                     ShearRelation::PaperAsWritten);
  EXPECT_NEAR(printed.shear_modulus, 0.5 * solid.g(), 1e-9 * solid.g());
  EXPECT_NEAR(printed.bulk, solid.p_wave() - 4.0 / 3.0 * 0.5 * solid.g(), 1e-9 * solid.k());
}

TEST(Moduli, PaperEquationAsWritten) {
  const Solid solid{3.0e8, 0.3};
  const auto e = protocol_strain(2e-6, 50);
  const ElasticModuli m =
      elastic_moduli({e, line(e, solid.paper_compression(), 1e5)}, {e, line(e, 2 * solid.g(), 0.0)},
                     CompressionRelation::PaperAsWritten, ShearRelation::PaperAsWritten);
  EXPECT_EQ(m.relation, CompressionRelation::PaperAsWritten);
  EXPECT_NEAR(m.young, solid.young, 1e-9 * solid.young);
  EXPECT_NEAR(m.poisson, solid.poisson, 1e-9);
  EXPECT_NEAR(m.bulk, solid.k(), 1e-9 * solid.k());
}

TEST(Moduli, NoisyCycleSlopeWithinItsErrorBar) {
  const auto e = protocol_strain(1e-6, 200);
  const double slope = 4e8;
  Gaussian g(5);
  std::vector<double> s;
  for (double x : e) s.push_back(7e5 + slope * x + 2.0 * g());  // 2 Pa noise on 400 Pa swings
  const CycleFit f = fit_cycle({e, s});
  EXPECT_NEAR(f.slope, slope, 4 * f.slope_stderr);
  // stderr = σ/sqrt(Σ(ε − ε̄)²), computed here from the strain path alone.
  double mean = 0.0, sxx = 0.0;
  for (double x : e) mean += x / e.size();
  for (double x : e) sxx += (x - mean) * (x - mean);
  EXPECT_NEAR(f.slope_stderr, 2.0 / std::sqrt(sxx), 0.15 * 2.0 / std::sqrt(sxx));
}

TEST(Moduli, EllipticalLoopHysteresis) {
  // ε = a sin θ, σ = k a sin θ + b cos θ encloses area πab; its bounding box is
  // 2a × 2sqrt(k²a² + b²).
  const double a = 1e-6, k = 3e8, b = 20.0;
  std::vector<double> e, s;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    e.push_back(a * std::sin(th));
    s.push_back(k * a * std::sin(th) + b * std::cos(th));
  }
  const CycleFit f = fit_cycle({e, s});
  EXPECT_NEAR(f.loop_area, kPi * a * b, 1e-5 * kPi * a * b);
  const double box = 2 * a * 2 * std::sqrt(k * k * a * a + b * b);
  EXPECT_NEAR(f.hysteresis_ratio, kPi * a * b / box, 1e-5 * kPi * a * b / box);
  EXPECT_NEAR(f.slope, k, 1e-9 * k);  // cos θ is orthogonal to sin θ over the full cycle
  ASSERT_TRUE(f.slope_strain_rising && f.slope_strain_falling);
  EXPECT_NE(*f.slope_strain_rising, *f.slope_strain_falling);
}

TEST(Moduli, UnphysicalPoissonRatioIsRefusedWithAReason) {
  const auto e = protocol_strain(1e-6, 20);
  // Paper relations (G = S/2): ν = 1 − M/(3S); M = S gives ν = 2/3 > 0.5.
  try {
    elastic_moduli({e, line(e, 1e8, 0)}, {e, line(e, 1e8, 0)}, CompressionRelation::PaperAsWritten,
                   ShearRelation::PaperAsWritten);
    FAIL() << "ν = 2/3 accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("Poisson ratio"), std::string::npos) << err.what();
    EXPECT_EQ(std::string(err.what()).find("nan"), std::string::npos) << err.what();
  }
  // Uniaxial relation: M/G = 1 has no solution; M/G = 1.2 gives ν < −1.
  EXPECT_THROW(elastic_moduli({e, line(e, 1e8, 0)}, {e, line(e, 1e8, 0)},
                              CompressionRelation::UniaxialStrain),
               InputError);
  EXPECT_THROW(elastic_moduli({e, line(e, 1.2e8, 0)}, {e, line(e, 1e8, 0)},
                              CompressionRelation::UniaxialStrain),
               InputError);
  // Paper relations: M > 6S gives ν < −1.
  EXPECT_THROW(elastic_moduli({e, line(e, 7e8, 0)}, {e, line(e, 1e8, 0)},
                              CompressionRelation::PaperAsWritten, ShearRelation::PaperAsWritten),
               InputError);
  // Opposite sign conventions.
  EXPECT_THROW(elastic_moduli({e, line(e, -4e8, 0)}, {e, line(e, 1e8, 0)}), InputError);
}

TEST(Moduli, RejectsBadCycles) {
  std::vector<double> e{0, 1e-6}, s{0, 100};
  EXPECT_THROW(fit_cycle({e, s}), InputError);
  std::vector<double> flat(10, 1e-6), s10(10, 5.0);
  EXPECT_THROW(fit_cycle({flat, s10}), InputError);
  auto e3 = protocol_strain(1e-6, 10);
  auto s3 = line(e3, 1e8, 0);
  s3[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fit_cycle({e3, s3}), InputError);
  s3.pop_back();
  EXPECT_THROW(fit_cycle({e3, s3}), InputError);
}

}  // namespace
}  // namespace gs::analysis
