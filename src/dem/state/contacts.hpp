#pragma once
// Contact storage at two levels, both sorted by (i, j) with i < j (slot indices):
//
//  * PairContacts, the Verlet list: every pair closer than r_i + r_j + skin at its build. It owns
//    the persistent per-pair data (tangential history, status) and is rebuilt when a bead has
//    moved more than skin/2.
//  * ContactCandidates, the thin list: the pairs of the Verlet list closer than
//    r_i + r_j + contact_skin at its build, with the per-pair constants the force loop needs laid
//    out contiguously. It is derived (rebuilt from the Verlet list when a bead has moved more than
//    contact_skin/2), so the force loop streams nearly only touching pairs, whose touching branch
//    is then well predicted. In a dense packing at rest this removes about a third of the pairs.
//
// Sign rule: the history xi of pair (i, j) is the tangential displacement of bead i relative to
// bead j at the contact point, so the tangential force on i is -k_t xi. Should a reordering of
// slots ever swap i and j, xi must be negated.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace gs::dem {

enum class ContactStatus : std::uint8_t { open = 0, sticking = 1, slipping = 2 };

struct PairContacts {
  std::vector<Index> i;
  std::vector<Index> j;
  std::vector<Vec3> tangential_displacement;  ///< history xi [m], zero while open
  std::vector<ContactStatus> status;          ///< of the last force evaluation
  /// first_of[p] .. first_of[p+1]: the pairs whose i is p (CSR, size n+1).
  std::vector<Index> first_of;

  std::size_t size() const { return i.size(); }
};

/// Constants of one bead-bead (or bead-wall) contact that depend only on the two beads, so that
/// the force loop needs three square roots per contact (distance, delta^(1/2), delta^(1/4)).
struct ContactCoefficients {
  Real radius_sum;     ///< r_i + r_j [m] (bead-wall: r_i)
  Real normal;         ///< 4/3 Y* sqrt(R*): F_n,el = normal * delta^(3/2) [N/m^(3/2)]
  Real damping;        ///< -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R*) m*): gamma_n = damping delta^(1/4)
  Real rolling_lever;  ///< R* [m] (bead-wall: unused, the lever is r - delta/2)
};

/// What one bead of a candidate receives: 48 bytes, which the bead pass reads as a 32-byte and a
/// 16-byte load (force[0..2], torque[0] | torque[1..2]). Both sides of every candidate are written
/// by the pair kernel and read back by the bead pass at every step, the largest part of the bytes
/// a step moves per candidate; padding them to a 64-byte line would move a third more. i_side[t]
/// holds the force and torque on i; j_side[j_slot[t]] holds the force on i and the torque on j
/// negated, so that j subtracts both (an open candidate's +0 changes no bit).
struct alignas(16) SideResult {
  Real force[3];   ///< [N]
  Real torque[3];  ///< [N m]
};

/// The contact constants of a thin list whose beads come in few kinds (the paper's two radii of
/// one material give three): entry c of each array is the ContactCoefficients of the candidates
/// of code c, and entry 0 is the inert padding's (all +0). The pair pass then streams one byte
/// per candidate instead of 32; a table entry is the very double the per-candidate array holds.
struct alignas(64) PairTable {
  static constexpr std::size_t kEntries = 8;  ///< one AVX-512 register of doubles
  Real radius_sum[kEntries] = {}, normal[kEntries] = {}, damping[kEntries] = {},
       rolling_lever[kEntries] = {};
};

/// The thin list's per-candidate data in structure-of-arrays form, candidate order, for the
/// vectorised pair pass (dem/simd/pair_kernel.hpp). Every array has padded_size() entries, a
/// multiple of kLanes; the padding entries are the inert candidate i = j = 0, radius_sum = 0,
/// which never touches.
struct CandidateLanes {
  /// Candidates per lane group: the widest kernel's (AVX-512, 8 doubles); block ranges and the
  /// padding are whole groups, so every kernel covers them in whole steps of its own width.
  static constexpr std::size_t kLanes = 8;

  std::vector<Index> i, j;
  /// j's periodic image in box lengths (-1, 0 or 1): the offset added to x_i - x_j is
  /// image_x box_x in x and image_z box_z in z (its y part is 0). One byte each instead of a
  /// double offset, since the pair pass streams these arrays at every step.
  std::vector<std::int8_t> image_x, image_z;
  Real box_x = 0, box_z = 0;  ///< the periodic box's lengths [m]
  /// The image offset of candidate t [m], as the pair pass computes it (exact: -L, +0 or L).
  Real offset_x(std::size_t t) const { return Real(image_x[t]) * box_x; }
  Real offset_z(std::size_t t) const { return Real(image_z[t]) * box_z; }
  std::vector<Real> radius_sum, normal, damping, rolling_lever;  ///< see ContactCoefficients
  /// Where the candidates' constants take at most PairTable::kEntries - 1 distinct values (bit
  /// for bit), `coded` is set and candidate t's are entry pair_code[t] of pair_table; the arrays
  /// above hold them all the same.
  std::vector<std::uint8_t> pair_code;
  PairTable pair_table;
  bool coded = false;
  /// Working copy of the pair's history xi [m] and status, loaded from PairContacts when the list
  /// is built and stored back by the stepper (Stepper::store_pair_history), so that PairContacts
  /// stays the state of record between runs.
  std::vector<Real> xi_x, xi_y, xi_z;
  std::vector<ContactStatus> status;
  /// Per-step results for i, in list order (the bead pass reads bead i's run of them). The
  /// stepper may fold them into rings that follow the slots in this array
  /// (dem/i_side_layout.hpp); a recorded evaluation leaves every record at its slot.
  std::vector<SideResult> i_side;
  /// Per-step results for j, in j's order (ContactCandidates::as_j), so that the bead pass reads
  /// them contiguously too: candidate t's record belongs at j_slot[t]. Padding candidates own the
  /// records past the real ones. The stepper may fold the slots into rings that follow them in
  /// this array (dem/j_side_layout.hpp); a recorded evaluation leaves every record at its slot.
  std::vector<SideResult> j_side;
  std::vector<Index> j_slot;

  std::size_t padded_size() const { return i.size(); }

  /// Room for `candidates` rounded up to whole lane groups, for a caller that then writes the
  /// inputs and history of every real candidate (build_contact_candidates): only the padding
  /// candidates are set, to the inert zeros of assign_zero, and the result records keep what
  /// they hold, since every pass writes each record it reads. A list's rebuild then does not
  /// stream all its arrays one more time (at 65,600 beads 28 MB, measured 2.4 ms a build).
  void resize_for_fill(std::size_t candidates) {
    const std::size_t padded = size_inputs(candidates, candidates);
    i_side.resize(padded);
    j_side.resize(padded);
  }

  /// Room for `candidates` rounded up to whole lane groups, every array zero filled: the inert
  /// padding candidate, and a zero start for the per-step results. j_slot is left to the caller.
  void assign_zero(std::size_t candidates) {
    const std::size_t padded = size_inputs(candidates, 0);
    i_side.assign(padded, SideResult{});
    j_side.assign(padded, SideResult{});
  }

 private:
  /// Sizes every input and history array for `candidates` rounded up to whole lane groups, sets
  /// entries from `inert_from` on to the inert candidate (zeros, open, code 0) and clears the
  /// table; returns the padded size.
  std::size_t size_inputs(std::size_t candidates, std::size_t inert_from) {
    const std::size_t padded = (candidates + kLanes - 1) / kLanes * kLanes;
    const auto fit = [&](auto& v, auto inert) {
      v.resize(padded);
      std::fill(v.begin() + std::ptrdiff_t(inert_from), v.end(), inert);
    };
    fit(i, Index(0));
    fit(j, Index(0));
    fit(image_x, std::int8_t(0));
    fit(image_z, std::int8_t(0));
    fit(pair_code, std::uint8_t(0));
    pair_table = PairTable{};
    coded = false;
    for (auto* v : {&radius_sum, &normal, &damping, &rolling_lever, &xi_x, &xi_y, &xi_z})
      fit(*v, 0.0);
    fit(status, ContactStatus::open);
    return padded;
  }
};

struct ContactCandidates {
  std::vector<Index> pair;  ///< index into PairContacts, increasing
  std::vector<Index> j;     ///< partner of the pair's i
  CandidateLanes lanes;     ///< per-candidate constants, history and results
  /// first_of[p] .. first_of[p+1]: candidates whose i is p; as_j_start/as_j: candidates whose j is
  /// p, in increasing order. These fix the order of every bead's force sum, which is what makes
  /// results independent of the thread count.
  std::vector<Index> first_of;
  std::vector<Index> as_j_start;
  std::vector<Index> as_j;

  std::size_t size() const { return pair.size(); }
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
