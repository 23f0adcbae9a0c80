#pragma once
// Shared fixtures of the io tests: a small packing with live contacts, and a bitwise comparison
// of two DemStates.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/rng.hpp"
#include "dem/build/random_packing.hpp"
#include "dem/stepper.hpp"

namespace gs::io::test {

/// 150 beads in a 3.5 mm periodic box between walls at y = 0 and 8 mm: a stress servo on the
/// top wall, a sine on the bottom wall, prescribed tangential motions on both, every law with
/// non-trivial parameters. The beads start in the lower 5.5 mm with random velocities; the 2000 g
/// gravity (test-only) and the servo's free approach compact them within ~10^4 steps of 80 ns,
/// so that sticking and slipping contacts with tangential history exist when the tests look.
inline dem::DemState make_packing() {
  using namespace gs::dem;
  DemState s;
  s.box = PeriodicBox(3.5e-3, 3.5e-3);
  s.walls[0].y = 0;
  s.walls[1].y = 8e-3;
  s.settings.gravity = Vec3(0, -2e4, 0);
  RandomPackingSpec spec;
  spec.count = 150;
  spec.seed = 11;
  spec.y_low = 0;
  spec.y_high = 5.5e-3;
  insert_random_packing(s, spec);
  const CounterRng rng(5, 1);
  std::uint64_t draw = 0;
  for (Vec3& v : s.particles.velocity)
    for (int c = 0; c < 3; ++c) v[c] = rng.uniform(draw++) - 0.5;  // [m/s]
  ServoLaw servo;
  servo.target_stress = 5e4;
  servo.max_speed = 6;
  servo.gain_p = 0.5;
  servo.gain_i = 500;
  s.walls[1].normal_law = servo;
  s.walls[1].tangential_law = RampLaw{{0, 1e-3}, {0, 1e-5}};
  s.walls[0].normal_law = SineLaw{0, 2e-6, 2 * 3.141592653589793 * 2e3, 0, 0.3};
  s.walls[0].tangential_law = TriangleLaw{0, 0.05, 5e-4, 0};
  return s;
}

/// A unique empty directory under the build tree, removed by the destructor. The process id is
/// part of its name: ctest runs each test case as a process of its own, several at a time, and
/// cases of one fixture ask for the same name.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(std::filesystem::path(GS_BINARY_DIR) / "test_scratch" /
              (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

inline bool same_law(const dem::MotionLaw& a, const dem::MotionLaw& b) {
  using namespace gs::dem;
  if (a.index() != b.index()) return false;
  if (const auto* r = std::get_if<RampLaw>(&a)) {
    const auto& q = std::get<RampLaw>(b);
    return same_bytes(r->times, q.times) && same_bytes(r->positions, q.positions);
  }
  if (const auto* p = std::get_if<PeriodServoLaw>(&a)) {
    const auto& q = std::get<PeriodServoLaw>(b);
    return same_bytes(p->history, q.history) && same_bytes(p->target_stress, q.target_stress) &&
           same_bytes(p->compliance, q.compliance) && same_bytes(p->gain_p, q.gain_p) &&
           same_bytes(p->gain_i, q.gain_i) && same_bytes(p->max_speed, q.max_speed) &&
           same_bytes(p->period_steps, q.period_steps) && p->filled == q.filled &&
           p->next == q.next && same_bytes(p->sum, q.sum) && same_bytes(p->integral, q.integral);
  }
  // The other laws are plain structs of doubles: compare them as bytes.
  return std::visit(
      [&](const auto& x) {
        using L = std::decay_t<decltype(x)>;
        if constexpr (std::is_empty_v<L>)
          return true;  // FixedLaw: its one byte is padding
        else
          return same_bytes(x, std::get<L>(b));
      },
      a);
}

#define GS_COMPARE(field) \
  if (!same_bytes(a.field, b.field)) out.push_back(#field)

/// Names of the members in which the two states differ, bitwise (memcmp: -0.0 != 0.0).
inline std::vector<std::string> differences(const dem::DemState& a, const dem::DemState& b) {
  std::vector<std::string> out;
  GS_COMPARE(material);
  GS_COMPARE(settings);
  if (!same_bytes(a.box.lx(), b.box.lx()) || !same_bytes(a.box.lz(), b.box.lz()))
    out.push_back("box");
  GS_COMPARE(particles.id);
  GS_COMPARE(particles.position);
  GS_COMPARE(particles.image);
  GS_COMPARE(particles.velocity);
  GS_COMPARE(particles.angular_velocity);
  GS_COMPARE(particles.force);
  GS_COMPARE(particles.torque);
  GS_COMPARE(particles.radius);
  GS_COMPARE(particles.mass);
  GS_COMPARE(particles.inv_mass);
  GS_COMPARE(particles.inv_inertia);
  GS_COMPARE(pairs.i);
  GS_COMPARE(pairs.j);
  GS_COMPARE(pairs.tangential_displacement);
  GS_COMPARE(pairs.status);
  GS_COMPARE(pairs.first_of);
  for (int w = 0; w < 2; ++w) {
    const std::string side = w ? " (top)" : " (bottom)";
    const std::size_t before = out.size();
    GS_COMPARE(wall_contacts.tangential_displacement[w]);
    GS_COMPARE(wall_contacts.status[w]);
    GS_COMPARE(walls[w].y);
    GS_COMPARE(walls[w].x);
    GS_COMPARE(walls[w].velocity_y);
    GS_COMPARE(walls[w].velocity_x);
    GS_COMPARE(walls[w].force);
    GS_COMPARE(walls[w].contacts);
    if (!same_law(a.walls[w].normal_law, b.walls[w].normal_law))
      out.push_back("walls[w].normal_law");
    if (!same_law(a.walls[w].tangential_law, b.walls[w].tangential_law))
      out.push_back("walls[w].tangential_law");
    for (std::size_t k = before; k < out.size(); ++k) out[k] += side;
  }
  GS_COMPARE(loads.external_force);
  GS_COMPARE(loads.zeroed_force_axes);
  GS_COMPARE(position_at_build);
  GS_COMPARE(list_valid);
  GS_COMPARE(rebuild_count);
  GS_COMPARE(forces_valid);
  GS_COMPARE(time);
  GS_COMPARE(step);
  return out;
}

inline std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Fails the test, listing the members that differ.
inline void expect_bitwise_equal(const dem::DemState& a, const dem::DemState& b) {
  const std::vector<std::string> d = differences(a, b);
  EXPECT_TRUE(d.empty()) << "states differ in: " << join(d);
}

#undef GS_COMPARE

}  // namespace gs::io::test
