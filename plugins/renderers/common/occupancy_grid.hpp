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
  /// Which bricks are occupied under the given table.
  void classify(const TableCopy& table);

  bool occupied(std::int64_t bx, std::int64_t by, std::int64_t bz) const {
    return occupied_[static_cast<std::size_t>(bx + bricks_[0] * (by + bricks_[1] * bz))] != 0;
  }
  const std::array<std::int64_t, 3>& bricks() const { return bricks_; }
  bool empty() const { return occupied_.empty(); }
  double occupiedFraction() const;

 private:
  struct Brick {
    float lo = 1.f, hi = 0.f;
    std::uint32_t firstBranch = 0, branchCount = 0;  // into branches_
  };
  std::array<std::int64_t, 3> bricks_{0, 0, 0};
  std::vector<Brick> info_;
  std::vector<lwv::BranchId> branches_;
  std::vector<std::uint8_t> occupied_;
};

}  // namespace lwv::rendering
