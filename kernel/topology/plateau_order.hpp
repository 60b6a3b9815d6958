// The order inside plateaus, by geometry instead of by index.
//
// The contour tree needs a total order of the voxels. Simulation of simplicity breaks ties by
// the voxel index, which on a plateau (saturated vessels, segmented or clipped data, integer
// data with few levels) is a ramp along x: a saturated ball on a saturated tube is no extremum
// of its own, and pieces of the plateau are cut apart by the row they start on. Here ties are
// broken by the depth of a voxel inside its plateau instead (the world distance, along the
// plateau, to the nearest voxel of the plateau that has a lower neighbour): a plateau's blobs
// then have their maxima at their centres and its necks become saddles, ranked by how much
// deeper a blob is than its neck. A plateau with no lower values beside it (a minimum, such as
// the background) keeps the index order: its voxels are never features a user strokes, and
// flooding it would cost a pass over most of the volume. The index still breaks what the depth
// leaves tied, so the order stays total.
//
// Keys: (the rank of the voxel's value) << placeBits | place, where place = half + depth
// (plateaus with lower values beside them) or half − 1 (every other voxel), half =
// 2^(placeBits−1). Values of at most 8 bits take 16-bit keys, depth in eighths of the smallest
// spacing saturating 16 voxels deep (a deeper blob's core still reaches its rim through the
// inscribed balls of its core's outer voxels); others 32-bit keys, depth in sixteenths (coarser where the
// place has too few bits for the grid's diagonal). Values keep their order: a key compares as
// its value does, and within a value as its place.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "core/memory/uninitialized_vector.hpp"
#include "topology/grid.hpp"

namespace lwv::kernel::topology {

/// How ties between equal values are broken.
enum class Ties : std::uint8_t {
  Geometry,  ///< by the depth inside the plateau (this file)
  Index,     ///< by the voxel index alone (simulation of simplicity)
};

const char* toString(Ties ties);

struct PlateauOrder {
  UninitializedVector<std::uint32_t> keys;    ///< per voxel, for values of more than 8 bits
  UninitializedVector<std::uint16_t> keys16;  ///< per voxel, for values of at most 8 bits
  // (both empty: no plateau, or no bits to spare below the values)
  unsigned placeBits = 0;           ///< the low bits of a key that hold the place in its plateau
  double depthPerStep = 0.0;        ///< world units of depth per step of the place
  std::uint64_t plateauVoxels = 0;  ///< voxels that have a neighbour of the same value

  bool refined() const { return !keys.empty() || !keys16.empty(); }
  /// Voxel v's key, from whichever of the two arrays holds them.
  std::uint32_t key(Vertex v) const;
  /// The depth (world units) that a key's place stands for: 0 at a plateau's lower boundary, in
  /// minimum plateaus and where the order is not refined.
  double depthOf(std::uint32_t key) const;
};

/// The refined keys of `volume` (spacing in world units per voxel step, each > 0). Returns an
/// order that is not refined when no two neighbours share a value, when the values need more
/// than 24 of the 32 bits (floats of more than 16 Mi distinct values), or for floats where fewer
/// than 1 % of the voxels have a neighbour of their value (ties are then rare; ranking the values
/// would cost a sort of them all).
PlateauOrder orderPlateaus(const Grid& grid, const lwv::VolumeView& volume, const std::array<double, 3>& spacing);

}  // namespace lwv::kernel::topology
