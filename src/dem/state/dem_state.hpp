#pragma once
// The complete dynamical state of one DEM system. Everything a resumed run needs to continue
// bitwise identically lives here (the stepper itself holds only scratch space).

#include <array>
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "dem/box/periodic_box.hpp"
#include "dem/material.hpp"
#include "dem/state/bead_loads.hpp"
#include "dem/state/contacts.hpp"
#include "dem/state/particles.hpp"
#include "dem/walls/wall.hpp"

namespace gs::dem {

struct StepSettings {
  Real dt = 8e-8;    ///< time step [s]; the paper's value is 0.25 Rayleigh times for r = 0.3 mm
  Real skin = 3e-5;  ///< Verlet skin [m]; the list is rebuilt when a bead has moved skin/2
  /// Margin of the thin contact list [m] (state/contacts.hpp), capped at `skin`; it is re-derived
  /// from the Verlet list when a bead has moved half of it. Affects speed, never results.
  Real contact_skin = 3e-6;
  Real contact_margin() const { return contact_skin < skin ? contact_skin : skin; }
  Vec3 gravity = Vec3::Zero();  ///< [m/s^2]; off by default, as in the paper
  /// A contact whose overlap exceeds this fraction of the smaller radius stops the run: Hertz
  /// theory is far outside its range there and the step is almost surely too large.
  Real overlap_limit = 0.1;
};

struct DemState {
  Material material;
  StepSettings settings;
  PeriodicBox box;
  Particles particles;
  PairContacts pairs;
  WallContacts wall_contacts;
  std::array<Wall, 2> walls;  ///< indexed by WallSide
  BeadLoads loads;            ///< external forces and force constraints (usually none)

  // Neighbour-list bookkeeping.
  std::vector<Vec3> position_at_build;  ///< positions when the list was last built
  bool list_valid = false;              ///< false: build before the next force evaluation
  std::int64_t rebuild_count = 0;

  // Velocity Verlet needs the forces of the previous evaluation for its first half kick.
  bool forces_valid = false;  ///< false: evaluate once (without advancing history) first

  Real time = 0;          ///< [s]
  std::int64_t step = 0;  ///< steps taken since the state was created
};

}  // namespace gs::dem
