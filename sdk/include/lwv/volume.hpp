// lwv SDK — read-only views of the scalar volume and of the label volume.
//
// Conventions (DESIGN.md, "Numerical conventions"):
//  * Voxel index space: x varies fastest, index = x + X·(y + Y·z); voxel centres sit at integer
//    coordinates 0 … N−1 on each axis. World position = index coordinate × spacing.
//  * The volume's box spans from the first to the last voxel centre: an axis-aligned ray through
//    the volume crosses N−1 voxel units on that axis.
//  * Scalars keep the file's type and units. For transfer-function lookup they are normalized to
//    [0,1] over the volume's finite value range [minValue, maxValue]; a constant volume
//    (minValue == maxValue) normalizes to 0 everywhere.
//
// Ownership: a view never owns its data. The kernel keeps the pointed-to voxels alive and
// unchanged for as long as it documents (for renderers: until the next setScene() call or the
// renderer's destruction). Views are plain values and are safe to read from any thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lwv {

/// The voxel types lwv reads. Multi-byte data in memory is always in the host's byte order.
enum class ScalarType : std::uint8_t { UInt8 = 0, UInt16 = 1, Int16 = 2, Float32 = 3 };

/// Size of one voxel of `type` in bytes.
constexpr std::size_t bytesPerVoxel(ScalarType type) noexcept {
  switch (type) {
    case ScalarType::UInt8: return 1;
    case ScalarType::UInt16: return 2;
    case ScalarType::Int16: return 2;
    case ScalarType::Float32: return 4;
  }
  return 0;
}

/// The CLI's name of a type: "uint8", "uint16", "int16", "float32".
constexpr const char* toString(ScalarType type) noexcept {
  switch (type) {
    case ScalarType::UInt8: return "uint8";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int16: return "int16";
    case ScalarType::Float32: return "float32";
  }
  return "unknown";
}

/// Grid size in voxels per axis (x, y, z); each ≥ 1 for a valid volume.
using Dims = std::array<std::uint32_t, 3>;

/// Number of voxels of a grid (no overflow for any grid the kernel accepts: it refuses grids of
/// more than 2^40 voxels).
constexpr std::size_t voxelCount(const Dims& d) noexcept {
  return std::size_t{d[0]} * std::size_t{d[1]} * std::size_t{d[2]};
}

/// Linear index of voxel (x, y, z).
constexpr std::size_t voxelIndex(const Dims& d, std::size_t x, std::size_t y, std::size_t z) noexcept {
  return x + std::size_t{d[0]} * (y + std::size_t{d[1]} * z);
}

/// A read-only view of a scalar volume.
struct VolumeView {
  Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  ///< world units per voxel step, each > 0
  ScalarType type = ScalarType::UInt8;
  const void* data = nullptr;  ///< voxelCount(dims) voxels of `type`, x fastest
  double minValue = 0.0;       ///< smallest finite value
  double maxValue = 0.0;       ///< largest finite value

  std::size_t size() const noexcept { return voxelCount(dims); }

  /// Value of voxel i in the volume's own units. Float data is returned as stored; the kernel
  /// replaces non-finite voxels before handing out a view, so this is always finite.
  double valueAt(std::size_t i) const noexcept {
    switch (type) {
      case ScalarType::UInt8: return static_cast<const std::uint8_t*>(data)[i];
      case ScalarType::UInt16: return static_cast<const std::uint16_t*>(data)[i];
      case ScalarType::Int16: return static_cast<const std::int16_t*>(data)[i];
      case ScalarType::Float32: return static_cast<const float*>(data)[i];
    }
    return 0.0;
  }

  /// Value of voxel i normalized to [0,1] over [minValue, maxValue] (0 for a constant volume).
  double normalizedAt(std::size_t i) const noexcept { return normalize(valueAt(i)); }

  /// Maps a value in the volume's units to [0,1] (clamped).
  double normalize(double v) const noexcept {
    const double span = maxValue - minValue;
    if (!(span > 0.0)) return 0.0;
    const double t = (v - minValue) / span;
    return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  }
};

/// Branch id of a voxel. Id 0 is the root branch; ids are dense, 0 … branchCount−1.
using BranchId = std::uint16_t;

/// A read-only view of the labelled volume: one BranchId per voxel, same grid as the volume.
struct LabelView {
  Dims dims{0, 0, 0};
  const BranchId* data = nullptr;
  std::size_t size() const noexcept { return voxelCount(dims); }
};

}  // namespace lwv
