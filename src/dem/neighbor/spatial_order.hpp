#pragma once
// Bead slots in cell order. The pair pass reads each partner's position, velocity and spin by
// slot; when neighbours in space are neighbours in memory those reads hit the L1 cache instead of
// L2. A confined packing barely rearranges, so ordering once (after generation or loading) keeps
// the benefit for a whole campaign, as LIGGGHTS' periodic atom sort does.

#include <vector>

#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// The slot order that sorts beads by the cell of a grid of interaction-range cells, cells
/// ordered y-major (layers), then z, then x; ties keep the current slot order. order[new] = old.
std::vector<Index> cell_order(const DemState& state);

/// Permutes every per-bead array of the state by `order` (order[new] = old) and carries the pair
/// histories over (negated where a pair's i and j swap, by the sign rule of state/contacts.hpp).
/// Ids are unchanged, so every result keyed by id is unchanged; the neighbour list is rebuilt at
/// the next force evaluation.
void permute_beads(DemState& state, const std::vector<Index>& order);

/// permute_beads(state, cell_order(state)).
void sort_beads_by_cell(DemState& state);

}  // namespace gs::dem
