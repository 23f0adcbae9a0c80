#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "pipeline/hash/canonical_json.hpp"

namespace gs::pipeline {
namespace {

using nlohmann::json;

TEST(CanonicalJson, SortsKeysAndDropsWhitespace) {
  json a = json::object();
  a["zeta"] = 1;
  a["alpha"] = {{"b", true}, {"a", nullptr}};
  a["mid"] = json::array({3, "x"});
  EXPECT_EQ(canonical_dump(a), R"({"alpha":{"a":null,"b":true},"mid":[3,"x"],"zeta":1})");
  // Same content parsed from text written in another order and layout.
  const json b = json::parse(R"({ "mid": [3, "x"], "zeta": 1, "alpha": {"b": true, "a": null} })");
  EXPECT_EQ(canonical_dump(a), canonical_dump(b));
}

TEST(CanonicalJson, EscapesStrings) {
  EXPECT_EQ(canonical_dump(json("a\"b\\c\n")), R"("a\"b\\c\n")");
}

TEST(CanonicalJson, DoublesRoundTripExactly) {
  // Random bit patterns cover subnormals, huge and tiny exponents and both signs.
  const CounterRng rng(2024, 7);
  int tested = 0;
  for (std::uint64_t k = 0; tested < 20000; ++k) {
    const std::uint64_t bits = rng.bits(k);
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    ++tested;
    const std::string text = canonical_double(x);
    const double back = std::strtod(text.c_str(), nullptr);
    std::uint64_t back_bits;
    std::memcpy(&back_bits, &back, sizeof back);
    ASSERT_EQ(back_bits, bits) << text;
  }
  // Shortest form: values typed by a person stay as typed.
  EXPECT_EQ(canonical_double(0.1), "0.1");
  EXPECT_EQ(canonical_double(0.22), "0.22");
  EXPECT_EQ(canonical_double(8e-8), "8e-08");
  // 0.1 + 0.2 is not 0.3, and the canonical text must say so.
  EXPECT_NE(canonical_double(0.1 + 0.2), canonical_double(0.3));
}

TEST(CanonicalJson, RefusesNonFiniteNumbersWithTheirPath) {
  const json j = {{"a", {{"b", std::numeric_limits<double>::quiet_NaN()}}}};
  try {
    canonical_dump(j);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.b"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::pipeline
