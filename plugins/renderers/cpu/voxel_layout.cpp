#include "voxel_layout.hpp"

#include <lwv/error.hpp>

namespace lwv::cpu {

VoxelLayout chooseLayout(const SceneShape& scene, const lwv::MemoryBudget& budget) {
  if (budget.fits(layoutBytes(VoxelLayout::Float, scene))) return VoxelLayout::Float;
  const std::uint64_t compact = layoutBytes(VoxelLayout::Compact, scene);
  if (budget.fits(compact)) return VoxelLayout::Compact;
  throw lwv::PluginError("cpu renderer: " + lwv::memoryRefusal("the volume's compact layout", compact, budget));
}

}  // namespace lwv::cpu
