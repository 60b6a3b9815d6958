#include "occupancy_grid.hpp"

#include <algorithm>
#include <numeric>

namespace lwv::rendering {

void OccupancyGrid::build(const SampledVolume& v) {
  for (int a = 0; a < 3; ++a) bricks_[a] = std::max<std::int64_t>(1, (std::int64_t{v.dims[a]} - 1 + kBrick - 1) / kBrick);
  info_.assign(static_cast<std::size_t>(bricks_[0] * bricks_[1] * bricks_[2]), {});
  branches_.clear();
  std::vector<lwv::BranchId> present;
  for (std::int64_t bz = 0; bz < bricks_[2]; ++bz)
    for (std::int64_t by = 0; by < bricks_[1]; ++by)
      for (std::int64_t bx = 0; bx < bricks_[0]; ++bx) {
        Brick& b = info_[static_cast<std::size_t>(bx + bricks_[0] * (by + bricks_[1] * bz))];
        present.clear();
        // Cells [8k, 8k+8] plus one voxel either side: the support of trilinear and of the
        // central differences used for shading samples inside the brick.
        const std::int64_t x0 = std::max<std::int64_t>(bx * kBrick - 1, 0), x1 = std::min<std::int64_t>(bx * kBrick + kBrick + 1, v.dims[0] - 1);
        const std::int64_t y0 = std::max<std::int64_t>(by * kBrick - 1, 0), y1 = std::min<std::int64_t>(by * kBrick + kBrick + 1, v.dims[1] - 1);
        const std::int64_t z0 = std::max<std::int64_t>(bz * kBrick - 1, 0), z1 = std::min<std::int64_t>(bz * kBrick + kBrick + 1, v.dims[2] - 1);
        for (std::int64_t z = z0; z <= z1; ++z)
          for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) {
              const float s = v.values[v.index(x, y, z)];
              b.lo = std::min(b.lo, s);
              b.hi = std::max(b.hi, s);
              const lwv::BranchId l = v.labelAt(x, y, z);
              if (std::find(present.begin(), present.end(), l) == present.end()) present.push_back(l);
            }
        b.firstBranch = static_cast<std::uint32_t>(branches_.size());
        b.branchCount = static_cast<std::uint32_t>(present.size());
        branches_.insert(branches_.end(), present.begin(), present.end());
      }
  occupied_.assign(info_.size(), 1);
}

void OccupancyGrid::classify(const TableCopy& table) {
  if (info_.empty() || table.rows == 0) return;
  for (std::size_t i = 0; i < info_.size(); ++i) {
    const Brick& b = info_[i];
    bool any = false;
    for (std::uint32_t k = 0; k < b.branchCount && !any; ++k) {
      const lwv::BranchId branch = branches_[b.firstBranch + k];
      const std::size_t row = std::min<std::size_t>(branch, table.rows - 1);
      if (table.styles[row].hidden) continue;
      any = table.maxAlpha(branch, b.lo, b.hi) > 0.f;
    }
    occupied_[i] = any ? 1 : 0;
  }
}

double OccupancyGrid::occupiedFraction() const {
  if (occupied_.empty()) return 1.0;
  return static_cast<double>(std::accumulate(occupied_.begin(), occupied_.end(), std::size_t{0})) /
         static_cast<double>(occupied_.size());
}

}  // namespace lwv::rendering
