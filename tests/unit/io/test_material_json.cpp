// The one material reader (src/io/material_json): the keys and ranges scenes and workflows share.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "io/material_json.hpp"

namespace gs::io {
namespace {

dem::Material read(const std::string& text) {
  const Json j = Json::parse(text);
  JsonReader r(j, "material");
  dem::Material m;
  parse_material(r, m);
  return m;
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialJson, TheLossCoefficientHasTwoNamesAndOneMeaning) {
  const dem::Material a = read(R"({"loss_coefficient": 0.0163})");
  const dem::Material b = read(R"({"damping_beta": 0.0163})");
  EXPECT_EQ(a.restitution, b.restitution);
  // The paper's beta = ln e / sqrt(ln^2 e + pi^2), as a magnitude.
  EXPECT_NEAR(-dem::damping_beta(a.restitution), 0.0163, 1e-12);
  EXPECT_EQ(read("{}").restitution, dem::Material{}.restitution);
}

TEST(MaterialJson, OutOfRangeValuesNameTheField) {
  EXPECT_NE(error_of(R"({"poisson_ratio": 0.5})").find("poisson_ratio"), std::string::npos);
  EXPECT_NE(error_of(R"({"restitution": 0})").find("restitution"), std::string::npos);
  EXPECT_NE(error_of(R"({"loss_coefficient": 1})").find("loss_coefficient"), std::string::npos);
  EXPECT_NE(error_of(R"({"restitution": 0.9, "damping_beta": 0.01})").find("damping_beta"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"youngs_modulus": -1})").find("youngs_modulus"), std::string::npos);
  EXPECT_NE(error_of(R"({"shear_modulus": 1e9})").find("shear_modulus"), std::string::npos)
      << "an unknown key is refused";
}

}  // namespace
}  // namespace gs::io
