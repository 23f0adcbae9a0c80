#pragma once
// Setting the bead-bead contact history of a state from a list of (i, j, xi) in any order and
// orientation: the list is stored as the state's PairContacts, sorted with i < j, and the next
// neighbour-list build carries it over (neighbor_list.cpp), as after a reordering of the beads.

#include <vector>

#include "dem/state/dem_state.hpp"

namespace gs::dem {

struct PairHistory {
  Index i, j;  ///< bead slots, i != j
  Vec3 xi;     ///< history of i relative to j (contacts.hpp sign rule) [m]
  ContactStatus status = ContactStatus::sticking;
};

/// Replaces s.pairs with `entries` (an entry with i > j is stored as (j, i, -xi)) and marks the
/// neighbour list for a rebuild. No pair may appear twice.
void set_pair_history(DemState& s, std::vector<PairHistory> entries);

}  // namespace gs::dem
