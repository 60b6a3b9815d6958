#include "features/background.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace lwv::kernel {

namespace {

constexpr int kBins = 256;
constexpr double kBackgroundShare = 0.9;   // of the border voxels
constexpr double kBackgroundWidth = 0.25;  // wider than this: the border holds no one background

int binOf(double normalized) { return std::clamp(static_cast<int>(normalized * kBins), 0, kBins - 1); }

// Calls f(index) for each voxel on one of the grid's six faces, once.
template <typename F>
void forEachBorderVoxel(const lwv::Dims& d, F&& f) {
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y) {
      const bool face = z == 0 || z + 1 == d[2] || y == 0 || y + 1 == d[1];
      for (std::uint32_t x = 0; x < d[0]; x += (face || d[0] < 2) ? 1 : d[0] - 1) f(lwv::voxelIndex(d, x, y, z));
    }
}

}  // namespace

BackgroundRange borderBackground(const lwv::VolumeView& volume) {
  std::vector<std::uint64_t> counts(kBins, 0);
  std::uint64_t total = 0;
  forEachBorderVoxel(volume.dims, [&](std::size_t i) { ++counts[static_cast<std::size_t>(binOf(volume.normalizedAt(i)))], ++total; });
  BackgroundRange out;
  if (total == 0) return out;
  const int mode = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  // Grow the interval from the mode towards the fuller neighbour until it holds the share.
  int lo = mode, hi = mode;
  std::uint64_t held = counts[static_cast<std::size_t>(mode)];
  while (static_cast<double>(held) < kBackgroundShare * static_cast<double>(total)) {
    const std::uint64_t left = lo > 0 ? counts[static_cast<std::size_t>(lo - 1)] : 0, right = hi + 1 < kBins ? counts[static_cast<std::size_t>(hi + 1)] : 0;
    if (lo > 0 && (left >= right || hi + 1 >= kBins)) held += counts[static_cast<std::size_t>(--lo)];
    else held += counts[static_cast<std::size_t>(++hi)];
  }
  out.mode = (mode + 0.5) / kBins;
  out.lo = static_cast<double>(lo) / kBins, out.hi = static_cast<double>(hi + 1) / kBins;
  out.found = out.hi - out.lo <= kBackgroundWidth;
  return out;
}

}  // namespace lwv::kernel
