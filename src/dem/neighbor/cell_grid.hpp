#pragma once
// A uniform cell grid over the box (periodic in x and z, open in y) binning beads by centre.

#include <vector>

#include "core/types.hpp"
#include "dem/box/periodic_box.hpp"

namespace gs::dem {

class CellGrid {
 public:
  /// Cells are at least `min_cell_size` wide, so that all partners of a bead lie in the 27 cells
  /// around its own. Beads are binned by counting sort, in slot order within each cell.
  CellGrid(const PeriodicBox& box, const std::vector<Vec3>& positions, Real min_cell_size);

  int cell_of(const Vec3& x) const;
  /// Distinct cells around `cell` (itself included); fewer than 27 when the grid is thin.
  const std::vector<int>& neighbors_of(int cell) const { return neighbors_[cell]; }
  /// Slots of the beads in `cell`, increasing.
  const Index* begin(int cell) const { return members_.data() + start_[cell]; }
  const Index* end(int cell) const { return members_.data() + start_[cell + 1]; }

 private:
  int nx_, ny_, nz_;
  Real y_min_, inv_cx_, inv_cy_, inv_cz_;
  std::vector<Index> start_, members_;
  std::vector<std::vector<int>> neighbors_;
};

}  // namespace gs::dem
