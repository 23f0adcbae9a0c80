#pragma once
// Persistent contact storage: the Verlet pair list with per-pair tangential history, and the
// bead-wall contacts (one slot per bead and wall).
//
// Sign rule: a pair is stored once with i < j (slot indices). Its history xi is the tangential
// displacement of bead i relative to bead j at the contact point, so the tangential force on i is
// -k_t xi. Should a reordering of slots ever swap the roles of i and j, xi must be negated.

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

enum class ContactStatus : std::uint8_t { open = 0, sticking = 1, slipping = 2 };

struct PairContacts {
  // The list, sorted by (i, j); rebuilt when a bead has moved more than half the skin.
  std::vector<Index> i;
  std::vector<Index> j;
  std::vector<Vec3> tangential_displacement;  ///< history xi [m], zero while open
  std::vector<ContactStatus> status;          ///< of the last force evaluation
  // first_of[p] .. first_of[p+1]: the pairs whose i is p (CSR, size n+1).
  std::vector<Index> first_of;
  // as_j_start[p] .. as_j_start[p+1]: entries of as_j listing, in increasing order, the pairs
  // whose j is p. Together with first_of this fixes the order in which a bead's pair
  // contributions are summed, which is what makes results independent of the thread count.
  std::vector<Index> as_j_start;
  std::vector<Index> as_j;
  // Per-step results of each pair, written by the pair pass and gathered by the bead pass.
  std::vector<Vec3> force_on_i;   ///< force on i; j receives the opposite [N]
  std::vector<Vec3> torque_on_i;  ///< [N m]
  std::vector<Vec3> torque_on_j;  ///< [N m]

  std::size_t size() const { return i.size(); }
};

/// Wall indices: the bottom wall's normal is +y, the top wall's -y.
enum WallSide : int { bottom = 0, top = 1 };

struct WallContacts {
  std::vector<Vec3> tangential_displacement[2];  ///< per bead, history xi against each wall [m]
  std::vector<ContactStatus> status[2];

  void resize(std::size_t n) {
    for (int w = 0; w < 2; ++w) {
      tangential_displacement[w].assign(n, Vec3::Zero());
      status[w].assign(n, ContactStatus::open);
    }
  }
};

}  // namespace gs::dem
