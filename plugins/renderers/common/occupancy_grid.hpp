// Empty-space skipping: the volume in bricks of 8³ cells; a brick is empty when every branch
// present in it (within the trilinear support) is hidden or has zero opacity over the brick's
// value range. Rebuilt from the current tables whenever they change: only what the scene needs is
// sampled.
#pragma once

#include <cstdint>
#include <vector>

#include "transfer_table.hpp"
#include "volume_sampler.hpp"

namespace lwv::rendering {

class OccupancyGrid {
 public:
  static constexpr int kBrick = 8;

  /// Per-brick value ranges and branch lists; depends on the volume only.
  void build(const SampledVolume& volume);
  /// The labels changed at some voxels (a split): the branch lists of the bricks whose support
  /// holds one of them are made again; value ranges stay. `dirty` has one flag per brick, as
  /// marked by markChanged. Every brick is occupied until the next classify.
  void relabel(const SampledVolume& volume, const std::vector<std::uint8_t>& dirty);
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
  void branchesIn(const SampledVolume& v, std::int64_t bx, std::int64_t by, std::int64_t bz, std::vector<lwv::BranchId>& present,
                  Brick* range) const;
  struct Brick {
    float lo = 1.f, hi = 0.f;
    std::uint32_t firstBranch = 0, branchCount = 0;  // into branches_
  };
  std::array<std::int64_t, 3> bricks_{0, 0, 0};
  std::vector<Brick> info_;
  std::vector<lwv::BranchId> branches_;
  std::vector<std::uint8_t> occupied_;
};

/// A scene's new labels (ABI 1.2 Renderer::updateLabels: a split or its undo) into a renderer's
/// copy of its volume, and the branch lists of the bricks around every voxel that changed (rows
/// that did not change are skipped whole). Returns false, taking nothing, when the labels do not
/// fit the copy (another grid, or a copy without labels): the renderer then sets the whole scene.
/// The occupancy needs a classify afterwards.
bool takeLabels(SampledVolume& volume, OccupancyGrid& occupancy, const lwv::LabelView& labels);

}  // namespace lwv::rendering
