#pragma once
// Consistency of a DemState's arrays: the conditions under which the stepper can index them
// without going out of bounds. Checked before a checkpoint is written (so that no file is
// produced that cannot be resumed) and after one is read (so that a hand-edited or foreign file
// is rejected with a message rather than crashing the stepper).

#include <string>

#include "dem/state/dem_state.hpp"

namespace gs::io {

/// Throws InputError "<context>: <what is inconsistent>" unless:
///  - every particle array has the size N of particles.position;
///  - the pair list is either empty (first_of empty, no pairs) or a valid CSR list: first_of of
///    size N+1 running from 0 to P, i[k] the row of pair k, i < j < N with j strictly increasing
///    within a row, and all per-pair arrays of size P;
///  - a list marked valid whose build positions have size N (the stepper then uses it as is)
///    is non-empty in the CSR sense (first_of of size N+1);
///  - the wall-contact arrays all have size 0 or N;
///  - every contact status is open, sticking or slipping;
///  - the box lengths are positive and finite and the wall contact counts are non-negative.
void check_state_layout(const dem::DemState& state, const std::string& context);

}  // namespace gs::io
