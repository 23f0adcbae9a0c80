// Stress servo on the top wall (src/dem/walls/motion_law.hpp, ServoLaw): a 200-bead packing of
// the paper's beads is compressed from a loose random insertion, then holds the target; a step of
// the target is followed. The servo must hold the wall stress within 1 % of the target on
// average over a holding window.

#include <gtest/gtest.h>

#include <variant>

#include "dem/observe/observables.hpp"
#include "dem/stepper.hpp"
#include "support/packing_rig.hpp"
#include "support/report.hpp"
#include "support/tolerance.hpp"

namespace gs::validation {
namespace {

struct StressWindow {
  double mean_top, mean_bottom, max_abs_error_top;  ///< [Pa]
};

/// Runs `settle` steps, then averages the wall stresses over `window` steps.
StressWindow hold(dem::Stepper& stepper, std::int64_t settle, std::int64_t window, double target) {
  stepper.run(settle);
  StressWindow w{0, 0, 0};
  for (std::int64_t k = 0; k < window; ++k) {
    stepper.run(1);
    const dem::WallStresses s = dem::wall_stresses(stepper.state());
    w.mean_top += s.normal[dem::top] / window;
    w.mean_bottom += s.normal[dem::bottom] / window;
    w.max_abs_error_top = std::max(w.max_abs_error_top, std::abs(s.normal[dem::top] - target));
  }
  return w;
}

TEST(Servo, ReachesAndHoldsTheTargetStress) {
  PackingRecipe recipe;
  recipe.count = 200;
  recipe.lx = recipe.lz = 3.5e-3;
  recipe.insert_height = 7e-3;
  recipe.target_stress = 1e5;
  recipe.compression_steps = 120000;  // 9.6 ms: the wall travels ~2.8 mm
  dem::DemState s = compressed_packing(recipe);
  ASSERT_TRUE(std::holds_alternative<dem::ServoLaw>(s.walls[dem::top].normal_law));
  report("servo_packing_fraction", dem::packing_fraction(s));
  dem::Stepper stepper(s, 1);

  // Paper material from here on (e = 0.95, air damping 1e-7 kg/s).
  const StressWindow first = hold(stepper, 10000, 20000, 1e5);
  report("servo_100kPa_rel_err_mean_top", relative_error(first.mean_top, 1e5));
  report("servo_100kPa_rel_err_mean_bottom", relative_error(first.mean_bottom, 1e5));
  report("servo_100kPa_max_rel_err_top", first.max_abs_error_top / 1e5);
  EXPECT_TRUE(near_relative("mean top-wall stress at 100 kPa", first.mean_top, 1e5, 1e-2));
  EXPECT_TRUE(near_relative("mean bottom-wall stress at 100 kPa", first.mean_bottom, 1e5, 1e-2));

  std::get<dem::ServoLaw>(s.walls[dem::top].normal_law).target_stress = 2e5;
  const StressWindow second = hold(stepper, 30000, 20000, 2e5);
  report("servo_200kPa_rel_err_mean_top", relative_error(second.mean_top, 2e5));
  report("servo_200kPa_rel_err_mean_bottom", relative_error(second.mean_bottom, 2e5));
  report("servo_200kPa_max_rel_err_top", second.max_abs_error_top / 2e5);
  EXPECT_TRUE(near_relative("mean top-wall stress at 200 kPa", second.mean_top, 2e5, 1e-2));
  EXPECT_TRUE(near_relative("mean bottom-wall stress at 200 kPa", second.mean_bottom, 2e5, 1e-2));
}

}  // namespace
}  // namespace gs::validation
