// Per trilinear cell (named by its lower corner voxel, as Cell::base), the largest of its 8
// corner scalars, rounded up to 1/255 of the value range, 1 byte per voxel. A sample's scalar is
// at most its cell's maximum, so a cell whose maximum lies below every table's first opacity
// (TableCopy::transparentBelow) gives a transparent sample without its 8 loads: the finest level
// of empty-space skipping, below the 8³ bricks. Depends on the volume only.
#pragma once

#include <cstdint>
#include <vector>

#include "volume_sampler.hpp"

namespace lwv::cpu {

class CellMaxima {
 public:
  void build(const rendering::SampledVolume& v);
  bool empty() const { return levels_.empty(); }

  /// The level below which a cell's samples are all below `transparentBelow` (normalized).
  static std::uint32_t levelFor(float transparentBelow);

  /// True if every scalar in the cell at `base` is below the value `level` was made for.
  bool below(std::size_t base, std::uint32_t level) const { return levels_[base] < level; }

 private:
  std::vector<std::uint8_t> levels_;  // ceil(255 · max of the cell's corners)
};

}  // namespace lwv::cpu
