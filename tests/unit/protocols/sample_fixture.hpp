#pragma once
// A small prepared sample shared by the protocol tests, built once per test binary.

#include <cmath>
#include <numbers>

#include "protocols/packing.hpp"
#include "protocols/preparation.hpp"

namespace gs::protocols::testing {

inline PackingParams small_packing(std::int64_t count, std::uint64_t seed) {
  PackingParams p;
  p.count = count;
  p.seed = seed;
  p.lx = p.lz = 2.6e-3;
  // Insert at a packing fraction of about 0.3 so compaction is short.
  // Mean bead volume of the 60/40 mass mix: 0.78 (3e-4)^3 + 0.22 (4e-4)^3 = 3.5e-11 (x 4 pi / 3).
  const double solid = count * 4.0 / 3.0 * std::numbers::pi * 3.5e-11;
  p.height = solid / (p.lx * p.lz * 0.3);
  return p;
}

/// Compaction to `stress` with the criterion on; fast servo settings for small samples.
inline dem::DemState prepared_sample(Real stress, std::int64_t count = 150,
                                     std::uint64_t seed = 3) {
  PackingResult packed = generate_packing(small_packing(count, seed));
  StageContext ctx;
  ctx.threads = 2;
  CompactionParams c;
  c.stress = stress;
  c.duration = 0.05;
  c.servo.gain_p = 0.05;
  packed.state.material.air_damping = 2e-5;  // quench the compaction's kinetic energy
  run_compaction(packed.state, c, ctx);
  RelaxationParams r;
  r.stress = stress;
  r.duration = 0.02;
  r.servo.gain_p = 0.05;
  run_relaxation(packed.state, r, ctx);
  packed.state.material.air_damping = 1e-7;
  return packed.state;
}

}  // namespace gs::protocols::testing
