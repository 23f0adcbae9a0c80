#include "dem/state/pair_history.hpp"

#include <algorithm>
#include <utility>

namespace gs::dem {

void set_pair_history(DemState& s, std::vector<PairHistory> entries) {
  const std::size_t n = s.particles.size();
  for (PairHistory& e : entries)
    if (e.i > e.j) {
      std::swap(e.i, e.j);
      e.xi = -e.xi;  // the history is that of the first bead relative to the second
    }
  std::sort(entries.begin(), entries.end(), [](const PairHistory& a, const PairHistory& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  PairContacts pairs;
  pairs.first_of.assign(n + 1, 0);
  for (const PairHistory& e : entries) {
    pairs.i.push_back(e.i);
    pairs.j.push_back(e.j);
    pairs.tangential_displacement.push_back(e.xi);
    pairs.status.push_back(e.status);
    ++pairs.first_of[e.i + 1];
  }
  for (std::size_t k = 0; k < n; ++k) pairs.first_of[k + 1] += pairs.first_of[k];
  s.pairs = std::move(pairs);
  s.list_valid = false;
}

}  // namespace gs::dem
