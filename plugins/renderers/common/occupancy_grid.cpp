#include "occupancy_grid.hpp"

#include <algorithm>
#include <numeric>

#include "parallel_slabs.hpp"

namespace lwv::rendering {

void OccupancyGrid::build(const SampledVolume& v) {
  for (int a = 0; a < 3; ++a) bricks_[a] = std::max<std::int64_t>(1, (std::int64_t{v.dims[a]} - 1 + kBrick - 1) / kBrick);
  info_.assign(static_cast<std::size_t>(bricks_[0] * bricks_[1] * bricks_[2]), {});
  // Layers of bricks in parallel, each with its own branch lists (offsets within the layer),
  // joined in brick order afterwards.
  std::vector<std::vector<lwv::BranchId>> layerBranches(static_cast<std::size_t>(bricks_[2]));
  forEachSlab(bricks_[2], [&](std::int64_t bz0, std::int64_t bz1) {
    std::vector<lwv::BranchId> present;
    for (std::int64_t bz = bz0; bz < bz1; ++bz) {
      auto& list = layerBranches[static_cast<std::size_t>(bz)];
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
                const std::size_t i = v.index(x, y, z);
                const float s = v.values[i];
                b.lo = std::min(b.lo, s);
                b.hi = std::max(b.hi, s);
                const lwv::BranchId l = v.labels.empty() ? lwv::BranchId{0} : v.labels[i];
                if (present.empty() || (present.back() != l && std::find(present.begin(), present.end(), l) == present.end()))
                  present.push_back(l);
              }
          b.firstBranch = static_cast<std::uint32_t>(list.size());
          b.branchCount = static_cast<std::uint32_t>(present.size());
          list.insert(list.end(), present.begin(), present.end());
        }
    }
  });
  branches_.clear();
  for (std::int64_t bz = 0; bz < bricks_[2]; ++bz) {
    const auto base = static_cast<std::uint32_t>(branches_.size());
    for (std::int64_t k = 0; k < bricks_[0] * bricks_[1]; ++k) info_[static_cast<std::size_t>(bz * bricks_[0] * bricks_[1] + k)].firstBranch += base;
    const auto& list = layerBranches[static_cast<std::size_t>(bz)];
    branches_.insert(branches_.end(), list.begin(), list.end());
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
