// Thread-count independence: a dense scene run with 1 and with 2 threads must give the same
// bytes in every state array (the stepper writes per-pair results, then sums them per bead in a
// fixed order, and reduces per-block partials in block order).

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/stepper.hpp"
#include "support/report.hpp"

namespace gs::validation {
namespace {

constexpr int kSide = 10, kLayers = 14;  // 1400 beads: 11 bead blocks of 128, > 2048 pairs
constexpr double kRadius = 3e-4, kSpacing = 5.98e-4;  // lattice neighbours overlap by 2 um

/// A jittered simple-cubic lattice of touching beads with random velocities and spins, between
/// a fixed bottom wall and a servo top wall, with the paper's material (friction, rolling
/// resistance and damping on).
dem::DemState dense_scene() {
  dem::DemState s;
  s.box = dem::PeriodicBox(kSide * kSpacing, kSide * kSpacing);
  s.walls[dem::bottom].y = 0.0;
  s.walls[dem::top].y = (kLayers - 1) * kSpacing + 2 * kRadius - 2e-6;
  dem::ServoLaw servo;
  servo.target_stress = 1e5;
  servo.max_speed = 1.0;
  servo.gain_p = 0.05;
  s.walls[dem::top].normal_law = servo;
  const CounterRng rng(5, 7);
  std::uint64_t draw = 0;
  auto uniform = [&] { return rng.uniform(draw++) - 0.5; };
  std::int64_t id = 0;
  for (int iy = 0; iy < kLayers; ++iy)
    for (int ix = 0; ix < kSide; ++ix)
      for (int iz = 0; iz < kSide; ++iz) {
        const Vec3 x((ix + 0.5) * kSpacing + 1e-6 * uniform(), kRadius - 1e-6 + iy * kSpacing,
                     (iz + 0.5) * kSpacing + 1e-6 * uniform());
        const Vec3 v(uniform(), uniform(), uniform()), w(uniform(), uniform(), uniform());
        s.particles.add(id++, kRadius, s.material.density, x, 0.4 * v, 2000.0 * w);
      }
  return s;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// The beads' state and forces, the pairs' histories and the rebuild count, byte for byte: what
// two steppers that differ only in how they compute must agree on.
void expect_same_state(const dem::DemState& a, const dem::DemState& b) {
  EXPECT_TRUE(same_bytes(a.particles.position, b.particles.position));
  EXPECT_TRUE(same_bytes(a.particles.velocity, b.particles.velocity));
  EXPECT_TRUE(same_bytes(a.particles.angular_velocity, b.particles.angular_velocity));
  EXPECT_TRUE(same_bytes(a.particles.force, b.particles.force));
  EXPECT_TRUE(same_bytes(a.particles.torque, b.particles.torque));
  EXPECT_TRUE(same_bytes(a.pairs.tangential_displacement, b.pairs.tangential_displacement));
  EXPECT_EQ(a.rebuild_count, b.rebuild_count);
}

// The dense scene run 1500 steps at 1 and 3 threads by a stepper as built and by one that
// `other_way` sets to compute another way; `check` sees both steppers, then the states must be
// the same bytes.
template <class Setup, class Check>
void expect_bytes_of_the_default(Setup other_way, Check check) {
  for (int threads : {1, 3}) {
    SCOPED_TRACE(threads);
    dem::DemState as_built = dense_scene(), other = dense_scene();
    dem::Stepper as_built_stepper(as_built, threads), other_stepper(other, threads);
    other_way(other_stepper);
    as_built_stepper.run(1500);
    other_stepper.run(1500);
    check(as_built_stepper, other_stepper);
    expect_same_state(as_built, other);
  }
}

TEST(Determinism, OneTwoAndThreeThreadsGiveIdenticalBytes) {
  dem::DemState one = dense_scene(), two = dense_scene(), three = dense_scene();
  dem::Stepper(one, 1).run(1500);
  dem::Stepper(two, 2).run(1500);
  // Three threads on two cores: uneven runs of blocks, whose boundaries the schedule moves.
  dem::Stepper(three, 3).run(1500);
  EXPECT_TRUE(same_bytes(one.particles.position, three.particles.position));
  EXPECT_TRUE(same_bytes(one.particles.velocity, three.particles.velocity));
  EXPECT_TRUE(same_bytes(one.particles.angular_velocity, three.particles.angular_velocity));
  EXPECT_TRUE(same_bytes(one.pairs.tangential_displacement, three.pairs.tangential_displacement));

  report("determinism_beads", double(one.particles.size()));
  report("determinism_pairs", double(one.pairs.size()));
  report("determinism_rebuilds", double(one.rebuild_count));
  ASSERT_GT(one.pairs.size(), 2u * 2048u) << "the pair pass must split into several tasks";
  ASSERT_GT(one.particles.size(), 2u * 512u) << "the bead pass must split into several blocks";
  ASSERT_GT(one.rebuild_count, 1);
  std::size_t touching = 0;
  for (auto st : one.pairs.status) touching += st != dem::ContactStatus::open;
  ASSERT_GT(touching, 1000u);

  const dem::Particles &p1 = one.particles, &p2 = two.particles;
  EXPECT_TRUE(same_bytes(p1.position, p2.position));
  EXPECT_TRUE(same_bytes(p1.image, p2.image));
  EXPECT_TRUE(same_bytes(p1.velocity, p2.velocity));
  EXPECT_TRUE(same_bytes(p1.angular_velocity, p2.angular_velocity));
  EXPECT_TRUE(same_bytes(p1.force, p2.force));
  EXPECT_TRUE(same_bytes(p1.torque, p2.torque));
  EXPECT_TRUE(same_bytes(one.pairs.i, two.pairs.i));
  EXPECT_TRUE(same_bytes(one.pairs.j, two.pairs.j));
  EXPECT_TRUE(same_bytes(one.pairs.tangential_displacement, two.pairs.tangential_displacement));
  EXPECT_TRUE(same_bytes(one.pairs.status, two.pairs.status));
  for (int w = 0; w < 2; ++w) {
    EXPECT_TRUE(same_bytes(one.wall_contacts.tangential_displacement[w],
                           two.wall_contacts.tangential_displacement[w]));
    EXPECT_TRUE(same_bytes(one.wall_contacts.status[w], two.wall_contacts.status[w]));
    EXPECT_EQ(std::memcmp(&one.walls[w].y, &two.walls[w].y, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(one.walls[w].force.data(), two.walls[w].force.data(), sizeof(Vec3)), 0);
  }
  EXPECT_EQ(std::get<dem::ServoLaw>(one.walls[dem::top].normal_law).integral,
            std::get<dem::ServoLaw>(two.walls[dem::top].normal_law).integral);
  EXPECT_EQ(one.rebuild_count, two.rebuild_count);
  EXPECT_EQ(one.step, two.step);
}

// Where the result records live (per-thread rings or the thin list's slots) changes speed only:
// the rings are in use here (a window of about three lattice layers against fourteen), with one
// run and with the uneven, moving runs of three threads.
TEST(Determinism, ResultRingsGiveTheBytesOfSlots) {
  expect_bytes_of_the_default([](dem::Stepper& slots) { slots.set_result_rings(false); },
                              [](const dem::Stepper& rings, const dem::Stepper& slots) {
                                const dem::JSideLayout& layout = rings.j_side_layout();
                                ASSERT_GT(layout.ring_size, 0u);
                                EXPECT_LT(layout.ring_size * 4, rings.candidates().size());
                                EXPECT_EQ(slots.j_side_layout().ring_size, 0u);
                                for (std::size_t ring : rings.i_side_layout().ring_size)
                                  EXPECT_GT(ring, 0u);
                              });
}

// The halo (ghost records, the candidates across runs evaluated twice) changes speed only; at 3
// threads on 2 cores it also runs a pass whose runs take turns on one thread, and which must
// not wait on each other.
TEST(Determinism, HaloGivesTheBytesOfRunsReadingEachOther) {
  for (const dem::HaloMode mode : {dem::HaloMode::always, dem::HaloMode::never}) {
    SCOPED_TRACE(int(mode));
    expect_bytes_of_the_default(
        [&](dem::Stepper& other) { other.set_halo_mode(mode); },
        [&](const dem::Stepper& as_built, const dem::Stepper& other) {
          const dem::StepperTimers &a = as_built.timers(), &o = other.timers();
          if (as_built.threads() == 1) return;
          // As built, the stepper measured both ways, switching between them.
          EXPECT_GT(a.halo_passes, 0);
          EXPECT_LT(a.halo_passes, a.multi_run_passes);
          EXPECT_EQ(o.halo_passes, mode == dem::HaloMode::always ? o.multi_run_passes : 0);
          if (mode == dem::HaloMode::always) {
            EXPECT_GT(other.halo_plan().evaluated_twice, 0u);
            EXPECT_GT(other.halo_plan().ghosts, 0u);
          }
        });
  }
}

// A trace of the force passes (bench run --pass-times) only watches: every step's pass is in it,
// each thread run within its pass, and the bytes are those of a stepper without one.
TEST(Determinism, APassTraceGivesTheBytesOfNone) {
  std::vector<dem::ForcePassTime> trace;
  expect_bytes_of_the_default(
      [&](dem::Stepper& traced) {
        trace.clear();
        traced.set_pass_trace(&trace);
      },
      [&](const dem::Stepper&, const dem::Stepper& traced) {
        // One pass per step, plus the first evaluation of the forces.
        ASSERT_EQ(trace.size(), 1501u);
        std::size_t multi_run = 0, laid_out = 0;
        for (const dem::ForcePassTime& t : trace) {
          ASSERT_FALSE(t.run_start.empty());
          ASSERT_LE(t.run_start.size(), std::size_t(traced.threads()));
          ASSERT_EQ(t.run_start.size(), t.run_end.size());
          multi_run += t.run_start.size() > 1;
          laid_out += t.laid_out;
          for (std::size_t r = 0; r < t.run_start.size(); ++r) {
            EXPECT_GE(t.run_start[r], 0.0);
            EXPECT_LE(t.run_start[r], t.run_end[r]);
            EXPECT_LE(t.run_end[r], t.seconds);
          }
        }
        EXPECT_EQ(std::int64_t(multi_run), traced.timers().multi_run_passes);
        if (traced.threads() > 1) {
          EXPECT_GT(laid_out, 0u);
        }
      });
}

// The table of pair kinds changes speed only: the stepper that reads the constants through it
// and one that reads them per candidate give the same bytes.
TEST(Determinism, PairTablesGiveTheBytesOfPerCandidateConstants) {
  expect_bytes_of_the_default(
      [](dem::Stepper& per_candidate) { per_candidate.set_pair_tables(false); },
      [](const dem::Stepper& coded, const dem::Stepper&) {
        ASSERT_TRUE(coded.candidates().lanes.coded);
      });
}

// The pair kernel's instruction set changes speed only: AVX2 and AVX-512 (where the CPU has it)
// give the same bytes, so a campaign cached or checkpointed on one node resumes on another.
TEST(Determinism, Avx2AndAvx512KernelsGiveIdenticalBytes) {
  if (!dem::isa_available(dem::PairKernelIsa::avx512) ||
      !dem::isa_available(dem::PairKernelIsa::avx2)) {
    GTEST_SKIP() << "needs both the AVX2 and the AVX-512 kernel on this CPU";
  }
  dem::DemState narrow = dense_scene(), wide = dense_scene();
  dem::Stepper narrow_stepper(narrow, 2), wide_stepper(wide, 2);
  narrow_stepper.set_pair_kernel_isa(dem::PairKernelIsa::avx2);
  wide_stepper.set_pair_kernel_isa(dem::PairKernelIsa::avx512);
  narrow_stepper.run(1500);
  wide_stepper.run(1500);
  expect_same_state(narrow, wide);
  EXPECT_TRUE(same_bytes(narrow.pairs.status, wide.pairs.status));
  EXPECT_EQ(std::memcmp(narrow.walls[dem::top].force.data(), wide.walls[dem::top].force.data(),
                        sizeof(Vec3)),
            0);
}

TEST(Determinism, AnUnavailableKernelIsAClearError) {
  dem::DemState s = dense_scene();
  dem::Stepper stepper(s, 1);
  for (dem::PairKernelIsa isa : {dem::PairKernelIsa::avx512, dem::PairKernelIsa::avx2})
    if (!dem::isa_available(isa)) {
      EXPECT_THROW(stepper.set_pair_kernel_isa(isa), InputError);
    }
  EXPECT_THROW(dem::parse_pair_kernel_isa("sse9", "GRAINSWEEP_SIMD"), InputError);
  EXPECT_EQ(dem::parse_pair_kernel_isa("scalar", "GRAINSWEEP_SIMD"), dem::PairKernelIsa::scalar);
}

}  // namespace
}  // namespace gs::validation
