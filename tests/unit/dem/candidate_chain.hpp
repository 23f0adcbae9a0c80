#pragma once
// A chain of beads with a thin list of fixed reach, for the tests of the force pass's layouts.

#include <cstddef>
#include <utility>
#include <vector>

#include "dem/j_side_layout.hpp"
#include "dem/state/contacts.hpp"

namespace gs::dem::fixture {

constexpr std::size_t kBlock = 2;

/// A chain of n beads in which bead k has the candidates (k, k + d) for every d in `reach`
/// (where k + d < n) and the pairs (k, j) of `extra` (j beyond every reach), in (i, j) order and
/// padded to whole lane groups, with the j-side slots, lane groups and first readers the stepper
/// derives from such a list.
struct Chain {
  ContactCandidates c;
  std::vector<std::size_t> groups;
  FirstReaders first_reader;
  std::size_t n = 0, blocks = 0;

  Chain(std::size_t beads, const std::vector<std::size_t>& reach,
        const std::vector<std::pair<std::size_t, std::size_t>>& extra = {})
      : n(beads) {
    blocks = (n + kBlock - 1) / kBlock;
    c.first_of.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t d : reach)
        if (k + d < n) {
          c.pair.push_back(Index(c.pair.size()));
          c.j.push_back(Index(k + d));
          c.lanes.i.push_back(Index(k));
          c.lanes.j.push_back(Index(k + d));
        }
      for (const auto& [i, j] : extra)
        if (i == k) {
          c.pair.push_back(Index(c.pair.size()));
          c.j.push_back(Index(j));
          c.lanes.i.push_back(Index(i));
          c.lanes.j.push_back(Index(j));
        }
      c.first_of[k + 1] = Index(c.j.size());
    }
    const std::size_t m = c.j.size();
    const std::size_t padded =
        (m + CandidateLanes::kLanes - 1) / CandidateLanes::kLanes * CandidateLanes::kLanes;
    c.lanes.i.resize(padded, 0);
    c.lanes.j.resize(padded, 0);
    c.as_j_start.assign(n + 1, 0);
    for (Index j : c.j) ++c.as_j_start[std::size_t(j) + 1];
    for (std::size_t q = 0; q < n; ++q) c.as_j_start[q + 1] += c.as_j_start[q];
    c.as_j.resize(m);
    std::vector<Index> fill(c.as_j_start.begin(), c.as_j_start.end() - 1);
    for (std::size_t t = 0; t < m; ++t) c.as_j[std::size_t(fill[std::size_t(c.j[t])]++)] = Index(t);
    c.lanes.j_slot.resize(padded);
    for (std::size_t e = 0; e < m; ++e) c.lanes.j_slot[std::size_t(c.as_j[e])] = Index(e);
    for (std::size_t t = m; t < padded; ++t) c.lanes.j_slot[t] = Index(t);
    groups = block_lane_groups(c, n, kBlock);
    first_reader = first_readers(c, groups, kBlock);
  }
};

}  // namespace gs::dem::fixture
