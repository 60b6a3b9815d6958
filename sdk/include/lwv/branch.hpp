// lwv SDK — the branches of the simplified branch decomposition of the contour tree.
//
// Each branch is a topological region of the volume (Guo & Yuan §5): the local transfer
// functions, the selection, locks and groups are all per branch. Values are in the volume's own
// units. Voxel positions are linear indices (x fastest, see volume.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

namespace lwv {

/// What a branch connects: a maximum to a saddle, a minimum to a saddle, or — for the single
/// root branch — the global minimum to the global maximum.
enum class BranchKind : std::uint8_t { Root = 0, Max = 1, Min = 2 };

constexpr const char* toString(BranchKind k) noexcept {
  switch (k) {
    case BranchKind::Root: return "root";
    case BranchKind::Max: return "max";
    case BranchKind::Min: return "min";
  }
  return "unknown";
}

/// A critical point of the volume: voxel index and value.
struct CriticalPoint {
  std::uint64_t index = 0;
  double value = 0.0;
};

/// One branch. For the root, `extremum` is the global maximum and `saddle` the global minimum.
struct BranchInfo {
  BranchId id = 0;
  BranchId parent = 0;          ///< the branch this one hangs on; the root is its own parent
  BranchKind kind = BranchKind::Root;
  CriticalPoint extremum;
  CriticalPoint saddle;
  double persistence = 0.0;     ///< |extremum − saddle| in the volume's units
  std::uint64_t voxels = 0;     ///< voxels labelled with this branch (pruned children folded in)
  double minValue = 0.0;        ///< value range of those voxels
  double maxValue = 0.0;
};

using BranchList = std::vector<BranchInfo>;

}  // namespace lwv
