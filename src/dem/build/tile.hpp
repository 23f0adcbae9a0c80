#pragma once
// Copies of a periodic packing side by side: a sample wider in x and z with the same height,
// the same local structure and the same wall stresses, for measuring how a cost grows with the
// bead count at a fixed sample height.

#include "dem/state/dem_state.hpp"

namespace gs::dem {

/// copies_x x copies_z images of `state` in x and z: the box grows to copies_x lx by copies_z lz,
/// every bead of image (a, b) sits at its position + (a lx, 0, b lz) with its velocities,
/// radius and mass, ids renumbered a-major after the originals (image (0, 0) keeps them).
/// Walls and material are kept, and the time and step count. A packing is periodic, so every
/// copy of a bead meets the same neighbours at the same separations and feels the same forces.
/// Throws gs::InputError when a copy count is < 1, or the state carries tangential histories
/// (copying them needs the contacts' periodic images, which a scene does not record) or
/// external loads.
DemState tiled(const DemState& state, int copies_x, int copies_z);

}  // namespace gs::dem
