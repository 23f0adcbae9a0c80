#pragma once
// Verlet pair list from a cell list, with persistent contact history.

#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// Largest interaction range of any pair: 2 r_max + skin [m].
Real interaction_range(const DemState& state);

/// Throws InputError when the box cannot hold the interaction range with a unique minimum image.
void check_box_fits(const DemState& state);

/// Wraps x and z into the box, rebuilds the pair list (all pairs closer than r_i + r_j + skin),
/// carries tangential history and status over for pairs present before, and records the
/// positions of this build. Deterministic: the list is sorted by (i, j) whatever the threads.
/// Must run inside the caller's task arena.
void build_neighbor_list(DemState& state);

}  // namespace gs::dem
