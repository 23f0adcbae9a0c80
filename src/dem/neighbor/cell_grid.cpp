#include "dem/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace gs::dem {

namespace {
int cells_along(Real length, Real min_size) {
  return std::max(1, static_cast<int>(std::floor(length / min_size)));
}
}  // namespace

CellGrid::CellGrid(const PeriodicBox& box, const std::vector<Vec3>& positions, Real min_cell_size) {
  Real y_min = 0, y_max = 0;
  if (!positions.empty()) {
    y_min = y_max = positions.front().y();
    for (const Vec3& x : positions) {
      y_min = std::min(y_min, x.y());
      y_max = std::max(y_max, x.y());
    }
  }
  y_min_ = y_min;
  nx_ = cells_along(box.lx(), min_cell_size);
  nz_ = cells_along(box.lz(), min_cell_size);
  ny_ = cells_along(y_max - y_min, min_cell_size);
  inv_cx_ = nx_ / box.lx();
  inv_cz_ = nz_ / box.lz();
  inv_cy_ = (y_max > y_min) ? ny_ / (y_max - y_min) : 0.0;

  const int cells = nx_ * ny_ * nz_;
  start_.assign(cells + 1, 0);
  std::vector<int> cell(positions.size());
  for (std::size_t p = 0; p < positions.size(); ++p) {
    cell[p] = cell_of(positions[p]);
    ++start_[cell[p] + 1];
  }
  for (int c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  members_.resize(positions.size());
  std::vector<Index> fill(start_.begin(), start_.end() - 1);
  for (std::size_t p = 0; p < positions.size(); ++p) members_[fill[cell[p]]++] = Index(p);

  neighbors_.resize(cells);
  for (int cx = 0; cx < nx_; ++cx)
    for (int cy = 0; cy < ny_; ++cy)
      for (int cz = 0; cz < nz_; ++cz) {
        std::vector<int>& list = neighbors_[(cx * ny_ + cy) * nz_ + cz];
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              const int y = cy + dy;
              if (y < 0 || y >= ny_) continue;
              const int x = (cx + dx + nx_) % nx_, z = (cz + dz + nz_) % nz_;
              list.push_back((x * ny_ + y) * nz_ + z);
            }
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
      }
}

int CellGrid::cell_of(const Vec3& x) const {
  // x and z are wrapped into [0, L) before binning; clamping only guards the last ulp.
  const int cx = std::clamp(static_cast<int>(x.x() * inv_cx_), 0, nx_ - 1);
  const int cz = std::clamp(static_cast<int>(x.z() * inv_cz_), 0, nz_ - 1);
  const int cy = std::clamp(static_cast<int>((x.y() - y_min_) * inv_cy_), 0, ny_ - 1);
  return (cx * ny_ + cy) * nz_ + cz;
}

}  // namespace gs::dem
