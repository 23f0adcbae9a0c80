#pragma once
// Observables computed on request from a DemState, or from the live state an observer sees
// (never inside the step). All sums run in slot
// order, so they are bitwise reproducible.

#include <vector>

#include "dem/observe/run_observer.hpp"
#include "dem/state/dem_state.hpp"

namespace gs::dem {

struct EnergyBreakdown {
  Real translational = 0;       ///< sum 1/2 m v^2 [J]
  Real rotational = 0;          ///< sum 1/2 I w^2 [J]
  Real normal_elastic = 0;      ///< Hertz energy 8/15 Y* sqrt(R*) delta^(5/2), beads and walls [J]
  Real tangential_elastic = 0;  ///< tangential springs 1/2 k_t |xi|^2 [J]
  Real kinetic() const { return translational + rotational; }
  Real total() const { return translational + rotational + normal_elastic + tangential_elastic; }
};

EnergyBreakdown energy(const DemState& state);

/// A selection of beads by slot: mask[k] != 0 selects bead k.
using BeadMask = std::vector<char>;

/// Beads whose centre lies in [y_low, y_high).
BeadMask beads_in_layer(const DemState& state, Real y_low, Real y_high);

struct ContactCounts {
  Index beads = 0;          ///< selected beads
  Index pair_contacts = 0;  ///< bead-bead contacts touching a selected bead
  Index pair_slipping = 0;  ///< of which at the Coulomb limit
  Index wall_contacts = 0;  ///< bead-wall contacts of selected beads
  Index wall_slipping = 0;
  Index contact_ends = 0;  ///< bead-bead contact ends on selected beads (2 per inner contact)
  Index rattlers = 0;      ///< selected beads with fewer than 2 contacts (walls included)

  /// Mean bead-bead contacts per selected bead (walls excluded).
  Real coordination() const { return beads ? Real(contact_ends) / beads : 0; }
  /// Same, counting wall contacts too.
  Real coordination_with_walls() const {
    return beads ? Real(contact_ends + wall_contacts) / beads : 0;
  }
  /// Mean bead-bead contacts per bead over the non-rattlers (beads with >= 2 contacts).
  Real coordination_without_rattlers = 0;
  /// Slipping contacts over all contacts touching the selection (paper's SCR), walls excluded.
  Real slipping_ratio() const { return pair_contacts ? Real(pair_slipping) / pair_contacts : 0; }
};

/// Counts contacts as of the last force evaluation. A bead-bead contact belongs to the selection
/// when either of its beads is selected.
ContactCounts count_contacts(const DemState& state, const BeadMask* select = nullptr);
/// The same during a run, from an observer.
ContactCounts count_contacts(const LiveState& live, const BeadMask* select = nullptr);
/// Only the bead-bead counts of a selection (beads, pair_contacts, pair_slipping, contact_ends:
/// what coordination() and slipping_ratio() read), without the per-bead tallies of rattlers and
/// walls: the form a sampler calls many times per drive period.
ContactCounts count_pair_contacts(const LiveState& live, const BeadMask& select);

/// Solid volume of the beads over the volume between the walls [-].
Real packing_fraction(const DemState& state);

/// The P-wave modulus along y of an affine deformation of the contact network [Pa]:
/// C_yyyy = (1/V) sum over touching pairs of |l|^2 (k_n n_y^4 + k_t (n_y^2 - n_y^4)), with the
/// branch vector l, its direction n, and the tangent stiffnesses k_n = 2 Y* sqrt(R* delta) and
/// k_t = 8 G* sqrt(R* delta) (0 without friction). Non-affine relaxation only lowers the true
/// modulus, so this is an upper bound (a factor 1.5 to 3 in jammed packings).
Real affine_p_wave_modulus(const DemState& state);

/// The normal contacts' share of it, the affine uniaxial (yy) modulus [Pa]:
/// M = (1/V) sum_c (dF_n/d delta) (b_c . y)^2 (n_c . y)^2 with b the branch vector; the cycles'
/// transit-time rule takes its wave speed from it.
Real affine_uniaxial_modulus(const DemState& state);

/// Normal (compressive positive) and shear stress on each wall [Pa].
struct WallStresses {
  Real normal[2];
  Real shear[2];
};
WallStresses wall_stresses(const DemState& state);

}  // namespace gs::dem
