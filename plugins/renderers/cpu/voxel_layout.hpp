// How the CPU renderer holds a scene's voxels, chosen from the memory available (issue 28):
//   float   — its own normalized float copy of the scalars and a copy of the labels, and the
//             precomputed gradients where asked for: the fastest, 7 B per voxel of its own
//             (+8 B packed gradients, +12 B the reference's float gradients);
//   compact — the scene's voxels and labels read in place, gradients on the fly: 1 B per voxel
//             of its own (the cell maxima), so that volume + labels + renderer stay within 4 B
//             per voxel for uint8 volumes.
// Both give identical images with gradients on the fly; the float layout is taken where it fits.
#pragma once

#include <cstdint>
#include <string>

#include <lwv/memory_budget.hpp>
#include <lwv/volume.hpp>

namespace lwv::cpu {

enum class VoxelLayout : std::uint8_t { Float, Compact };

inline const char* nameOf(VoxelLayout layout) { return layout == VoxelLayout::Float ? "float" : "compact"; }

/// What a scene asks of the layouts.
struct SceneShape {
  std::uint64_t voxels = 0;
  lwv::ScalarType type = lwv::ScalarType::UInt8;
  bool labels = false, property = false;
};

/// The renderer's own bytes for the scene's voxels in each layout, gradients apart (they are
/// asked for on their own: precomputedGradientBytes).
inline std::uint64_t layoutBytes(VoxelLayout layout, const SceneShape& s) {
  const std::uint64_t maxima = 1, property = s.property ? 4 : 0;  // the property stays a float copy in both
  if (layout == VoxelLayout::Float) return s.voxels * (4 + (s.labels ? 2 : 0) + maxima + property);
  const std::uint64_t table = lwv::bytesPerVoxel(s.type) == 2 ? 65536 * 4 : 256 * 4;
  return s.voxels * (maxima + property) + table;
}

/// Precomputed gradients: packed with the scalars (float marching) or as floats (the reference).
inline std::uint64_t precomputedGradientBytes(std::uint64_t voxels, bool reference) { return voxels * (reference ? 12 : 8); }

/// The float layout where it fits, else the compact one; throws lwv::PluginError naming the
/// compact layout's need and the budget where neither fits. The environment variable
/// LWV_CPU_LAYOUT ("float" or "compact"; "auto" or unset: the choice above) forces one, for
/// benchmarks and for keeping memory low; a forced layout that does not fit is refused alike.
VoxelLayout chooseLayout(const SceneShape& scene, const lwv::MemoryBudget& budget);

}  // namespace lwv::cpu
