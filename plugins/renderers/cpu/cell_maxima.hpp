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
  /// From any voxel reader (voxel_values.hpp): values[i] the normalized scalar of voxel i.
  template <typename Values>
  void build(const lwv::Dims& dims, const Values& values);
  bool empty() const { return levels_.empty(); }
  std::uint64_t bytes() const { return levels_.size(); }

  /// The level below which a cell's samples are all below `transparentBelow` (normalized).
  static std::uint32_t levelFor(float transparentBelow);
  /// ceil(255 · value), clamped to a byte.
  static std::uint8_t levelOf(float value);

  /// True if every scalar in the cell at `base` is below the value `level` was made for.
  bool below(std::size_t base, std::uint32_t level) const { return levels_[base] < level; }

 private:
  /// The cells' maxima from each voxel's own level, in place (max and the rounding up commute).
  void spreadOverCells(const lwv::Dims& dims);

  std::vector<std::uint8_t> levels_;  // ceil(255 · max of the cell's corners)
};

template <typename Values>
void CellMaxima::build(const lwv::Dims& dims, const Values& values) {
  // Each voxel's level first, then the maximum over its cell: no float copy of the maxima (which
  // took 4 B per voxel more at the renderer's peak).
  levels_.resize(lwv::voxelCount(dims));
  for (std::size_t i = 0; i < levels_.size(); ++i) levels_[i] = levelOf(values[i]);
  spreadOverCells(dims);
}

}  // namespace lwv::cpu
