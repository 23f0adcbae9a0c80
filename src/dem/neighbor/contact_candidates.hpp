#pragma once
// The thin contact list derived from the Verlet list (see state/contacts.hpp).

#include <vector>

#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// Rebuilds `out` from state.pairs: the pairs closer than r_i + r_j + settings.contact_margin()
/// now, with their image codes, per-pair constants and the summation order (CSR by i, transpose by
/// j). Must run inside the caller's task arena. Deterministic for any thread count.
void build_contact_candidates(const DemState& state, const ContactConstants& constants,
                              ContactCandidates& out);

/// Codes the constants of the first `candidates` candidates of `lanes` into lanes.pair_table
/// (CandidateLanes::coded) where they take at most PairTable::kEntries - 1 distinct values, bit
/// for bit, in the order they first appear; else leaves lanes uncoded. The padding keeps code 0.
void code_pair_constants(CandidateLanes& lanes, std::size_t candidates);

}  // namespace gs::dem
