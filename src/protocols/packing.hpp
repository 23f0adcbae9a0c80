#pragma once
// Stage 1: packing generation (paper, "Granular sample preparation").

#include <cstdint>

#include "dem/build/random_packing.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::protocols {

struct PackingParams {
  std::int64_t count = 4100;       ///< beads (paper: about 4100)
  Real radius_small = 3e-4;        ///< r1 [m]
  Real radius_large = 4e-4;        ///< r2 [m]
  Real mass_fraction_small = 0.6;  ///< 60 % of the mass in r1 beads
  Real lx = 1e-2, lz = 1e-2;       ///< periodic box [m]
  Real height = 2.5e-2;            ///< l_y^0, wall gap at insertion [m]
  std::uint64_t seed = 1;
  dem::Material material;      ///< paper defaults
  dem::StepSettings settings;  ///< dt, skin, ...
};

struct PackingResult {
  dem::DemState state;
  dem::RandomPackingReport report;
};

/// Random non-overlapping insertion between fixed walls at y = 0 and y = height. Same seed, same
/// packing, on any thread count.
PackingResult generate_packing(const PackingParams& params);

}  // namespace gs::protocols
