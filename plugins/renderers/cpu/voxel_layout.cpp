#include "voxel_layout.hpp"

#include <cstdlib>

#include <lwv/error.hpp>

namespace lwv::cpu {

namespace {

enum class Forced { None, Float, Compact };

Forced forcedLayout() {
  const char* text = std::getenv("LWV_CPU_LAYOUT");
  const std::string value = text ? text : "";
  if (value.empty() || value == "auto") return Forced::None;
  if (value == "float") return Forced::Float;
  if (value == "compact") return Forced::Compact;
  throw lwv::PluginError("cpu renderer: LWV_CPU_LAYOUT is '" + value + "', not auto, float or compact");
}

VoxelLayout fitting(VoxelLayout layout, const SceneShape& scene, const lwv::MemoryBudget& budget) {
  const std::uint64_t need = layoutBytes(layout, scene);
  if (budget.fits(need)) return layout;
  const std::string what = std::string("the volume's ") + nameOf(layout) + " layout";
  throw lwv::PluginError("cpu renderer: " + lwv::memoryRefusal(what, need, budget));
}

}  // namespace

VoxelLayout chooseLayout(const SceneShape& scene, const lwv::MemoryBudget& budget) {
  switch (forcedLayout()) {
    case Forced::Float: return fitting(VoxelLayout::Float, scene, budget);
    case Forced::Compact: return fitting(VoxelLayout::Compact, scene, budget);
    case Forced::None: break;
  }
  if (budget.fits(layoutBytes(VoxelLayout::Float, scene))) return VoxelLayout::Float;
  return fitting(VoxelLayout::Compact, scene, budget);
}

}  // namespace lwv::cpu
