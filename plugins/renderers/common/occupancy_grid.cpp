#include "occupancy_grid.hpp"

#include <algorithm>
#include <numeric>

#include "parallel_slabs.hpp"

namespace lwv::rendering {

void OccupancyGrid::joinLayers(const std::vector<std::vector<lwv::BranchId>>& layerBranches) {
  branches_.clear();
  for (std::int64_t bz = 0; bz < bricks_[2]; ++bz) {
    const auto base = static_cast<std::uint32_t>(branches_.size());
    for (std::int64_t k = 0; k < bricks_[0] * bricks_[1]; ++k) info_[static_cast<std::size_t>(bz * bricks_[0] * bricks_[1] + k)].firstBranch += base;
    const auto& list = layerBranches[static_cast<std::size_t>(bz)];
    branches_.insert(branches_.end(), list.begin(), list.end());
  }
  occupied_.assign(info_.size(), 1);
}

void OccupancyGrid::markChanged(std::int64_t x, std::int64_t y, std::int64_t z, std::vector<std::uint8_t>& dirty) const {
  // Brick k's support spans voxels 8k − 1 … 8k + 9 on each axis.
  auto span = [](std::int64_t c, std::int64_t count, std::int64_t& lo, std::int64_t& hi) {
    lo = std::max<std::int64_t>(0, (c - kBrick - 1 + kBrick - 1) / kBrick);
    hi = std::min<std::int64_t>(count - 1, (c + 1) / kBrick);
  };
  std::int64_t x0, x1, y0, y1, z0, z1;
  span(x, bricks_[0], x0, x1), span(y, bricks_[1], y0, y1), span(z, bricks_[2], z0, z1);
  for (std::int64_t bz = z0; bz <= z1; ++bz)
    for (std::int64_t by = y0; by <= y1; ++by)
      for (std::int64_t bx = x0; bx <= x1; ++bx) dirty[static_cast<std::size_t>(bx + bricks_[0] * (by + bricks_[1] * bz))] = 1;
}

void OccupancyGrid::relabel(const SampledVolume& v, const std::vector<std::uint8_t>& dirty) {
  std::vector<lwv::BranchId> kept, present;
  kept.reserve(branches_.size());
  for (std::int64_t bz = 0; bz < bricks_[2]; ++bz)
    for (std::int64_t by = 0; by < bricks_[1]; ++by)
      for (std::int64_t bx = 0; bx < bricks_[0]; ++bx) {
        const auto i = static_cast<std::size_t>(bx + bricks_[0] * (by + bricks_[1] * bz));
        Brick& b = info_[i];
        if (dirty[i]) {
          branchesIn<FloatValuesOf>(v.dims, nullptr, LabelsOf{v}, bx, by, bz, present, nullptr);
        } else {
          present.assign(branches_.begin() + b.firstBranch, branches_.begin() + b.firstBranch + b.branchCount);
        }
        b.firstBranch = static_cast<std::uint32_t>(kept.size());
        b.branchCount = static_cast<std::uint32_t>(present.size());
        kept.insert(kept.end(), present.begin(), present.end());
      }
  branches_ = std::move(kept);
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

bool takeLabels(SampledVolume& volume, OccupancyGrid& occupancy, const lwv::LabelView& labels) {
  if (!labels.data || labels.dims != volume.dims || volume.labels.size() != labels.size() || occupancy.empty()) return false;
  const auto& bricks = occupancy.bricks();
  std::vector<std::uint8_t> dirty(static_cast<std::size_t>(bricks[0] * bricks[1] * bricks[2]), 0);
  const auto& d = volume.dims;
  for (std::int64_t z = 0; z < d[2]; ++z)
    for (std::int64_t y = 0; y < d[1]; ++y) {
      const std::size_t row = volume.index(0, y, z);
      lwv::BranchId* mine = volume.labels.data() + row;
      const lwv::BranchId* theirs = labels.data + row;
      if (std::equal(theirs, theirs + d[0], mine)) continue;
      for (std::int64_t x = 0; x < d[0]; ++x)
        if (mine[x] != theirs[x]) mine[x] = theirs[x], occupancy.markChanged(x, y, z, dirty);
    }
  occupancy.relabel(volume, dirty);
  return true;
}

double OccupancyGrid::occupiedFraction() const {
  if (occupied_.empty()) return 1.0;
  return static_cast<double>(std::accumulate(occupied_.begin(), occupied_.end(), std::size_t{0})) /
         static_cast<double>(occupied_.size());
}

}  // namespace lwv::rendering
