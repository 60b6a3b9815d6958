// Empty-space skipping: the volume in bricks of 8³ cells; a brick is empty when every branch
// present in it (within the trilinear support) is hidden or has zero opacity over the brick's
// value range. Rebuilt from the current tables whenever they change: only what the scene needs is
// sampled.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "parallel_slabs.hpp"
#include "transfer_table.hpp"
#include "volume_sampler.hpp"

namespace lwv::rendering {

class OccupancyGrid {
 public:
  static constexpr int kBrick = 8;

  /// Per-brick value ranges and branch lists; depends on the volume only.
  void build(const SampledVolume& volume) { build(volume.dims, FloatValuesOf{volume}, LabelsOf{volume}); }
  /// The same from any voxels: value(i) the normalized scalar of voxel i, label(i) its branch
  /// (the CPU renderer's compact layout reads the scene's own arrays in place).
  template <typename Value, typename Label>
  void build(const lwv::Dims& dims, const Value& value, const Label& label);
  /// The labels changed at some voxels (a split): the branch lists of the bricks whose support
  /// holds one of them are made again; value ranges stay. `dirty` has one flag per brick, as
  /// marked by markChanged. Every brick is occupied until the next classify.
  void relabel(const SampledVolume& volume, const std::vector<std::uint8_t>& dirty);
  /// The renderer's float copy of the scalars and its labels, as build() reads them.
  struct FloatValuesOf {
    const SampledVolume& v;
    float operator()(std::size_t i) const { return v.values[i]; }
  };
  struct LabelsOf {
    const SampledVolume& v;
    lwv::BranchId operator()(std::size_t i) const { return v.labels.empty() ? lwv::BranchId{0} : v.labels[i]; }
  };
  /// Marks in `dirty` (one flag per brick) the bricks whose support holds voxel (x, y, z).
  void markChanged(std::int64_t x, std::int64_t y, std::int64_t z, std::vector<std::uint8_t>& dirty) const;
  /// Which bricks are occupied under the given table.
  void classify(const TableCopy& table);

  bool occupied(std::int64_t bx, std::int64_t by, std::int64_t bz) const {
    return occupied_[static_cast<std::size_t>(bx + bricks_[0] * (by + bricks_[1] * bz))] != 0;
  }
  const std::array<std::int64_t, 3>& bricks() const { return bricks_; }
  bool empty() const { return occupied_.empty(); }
  double occupiedFraction() const;

 private:
  struct Brick;
  /// The branches present in a brick's support, each once, in order of first appearance.
  /// `value` null: the range is not wanted.
  template <typename Value, typename Label>
  void branchesIn(const lwv::Dims& dims, const Value* value, const Label& label, std::int64_t bx, std::int64_t by,
                  std::int64_t bz, std::vector<lwv::BranchId>& present, Brick* range) const;
  /// The layers' branch lists into one, in brick order; every brick occupied until classify.
  void joinLayers(const std::vector<std::vector<lwv::BranchId>>& layerBranches);
  struct Brick {
    float lo = 1.f, hi = 0.f;
    std::uint32_t firstBranch = 0, branchCount = 0;  // into branches_
  };
  std::array<std::int64_t, 3> bricks_{0, 0, 0};
  std::vector<Brick> info_;
  std::vector<lwv::BranchId> branches_;
  std::vector<std::uint8_t> occupied_;
};

template <typename Value, typename Label>
void OccupancyGrid::branchesIn(const lwv::Dims& d, const Value* value, const Label& label, std::int64_t bx, std::int64_t by,
                               std::int64_t bz, std::vector<lwv::BranchId>& present, Brick* range) const {
  present.clear();
  // Cells [8k, 8k+8] plus one voxel either side: the support of trilinear and of the central
  // differences used for shading samples inside the brick.
  const std::int64_t x0 = std::max<std::int64_t>(bx * kBrick - 1, 0), x1 = std::min<std::int64_t>(bx * kBrick + kBrick + 1, d[0] - 1);
  const std::int64_t y0 = std::max<std::int64_t>(by * kBrick - 1, 0), y1 = std::min<std::int64_t>(by * kBrick + kBrick + 1, d[1] - 1);
  const std::int64_t z0 = std::max<std::int64_t>(bz * kBrick - 1, 0), z1 = std::min<std::int64_t>(bz * kBrick + kBrick + 1, d[2] - 1);
  for (std::int64_t z = z0; z <= z1; ++z)
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) {
        const auto i = static_cast<std::size_t>(x + std::int64_t{d[0]} * (y + std::int64_t{d[1]} * z));
        if (range && value) {
          const float s = (*value)(i);
          range->lo = std::min(range->lo, s);
          range->hi = std::max(range->hi, s);
        }
        const lwv::BranchId l = label(i);
        if (present.empty() || (present.back() != l && std::find(present.begin(), present.end(), l) == present.end()))
          present.push_back(l);
      }
}

template <typename Value, typename Label>
void OccupancyGrid::build(const lwv::Dims& dims, const Value& value, const Label& label) {
  for (int a = 0; a < 3; ++a) bricks_[a] = std::max<std::int64_t>(1, (std::int64_t{dims[a]} - 1 + kBrick - 1) / kBrick);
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
          branchesIn(dims, &value, label, bx, by, bz, present, &b);
          b.firstBranch = static_cast<std::uint32_t>(list.size());
          b.branchCount = static_cast<std::uint32_t>(present.size());
          list.insert(list.end(), present.begin(), present.end());
        }
    }
  });
  joinLayers(layerBranches);
}

/// A scene's new labels (ABI 1.2 Renderer::updateLabels: a split or its undo) into a renderer's
/// copy of its volume, and the branch lists of the bricks around every voxel that changed (rows
/// that did not change are skipped whole). Returns false, taking nothing, when the labels do not
/// fit the copy (another grid, or a copy without labels): the renderer then sets the whole scene.
/// The occupancy needs a classify afterwards.
bool takeLabels(SampledVolume& volume, OccupancyGrid& occupancy, const lwv::LabelView& labels);

}  // namespace lwv::rendering
