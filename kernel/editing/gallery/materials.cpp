#include "editing/gallery/materials.hpp"

#include <algorithm>
#include <cmath>

namespace lwv::kernel {

namespace {

constexpr int kBins = 256;
int binOf(double normalized) { return std::clamp(static_cast<int>(normalized * kBins), 0, kBins - 1); }

}  // namespace

std::vector<double> materialThickness(const lwv::VolumeView& volume, const std::vector<double>& centers, double bumpWidth) {
  // Each bin belongs to the bump whose flat top or ramps cover it (the nearest centre), or none.
  std::vector<int> classOfBin(kBins, -1);
  for (int b = 0; b < kBins; ++b) {
    const double v = (b + 0.5) / kBins;
    double best = bumpWidth / 2;
    for (std::size_t k = 0; k < centers.size(); ++k)
      if (std::abs(v - centers[k]) <= best) best = std::abs(v - centers[k]), classOfBin[static_cast<std::size_t>(b)] = static_cast<int>(k);
  }
  const lwv::Dims d = volume.dims;
  std::vector<std::int16_t> cls(volume.size());
  for (std::size_t i = 0; i < cls.size(); ++i) cls[i] = static_cast<std::int16_t>(classOfBin[static_cast<std::size_t>(binOf(volume.normalizedAt(i)))]);
  std::vector<double> voxels(centers.size(), 0.0), faces(centers.size(), 0.0);
  auto face = [&](int a, int b) {
    if (a == b) return;
    if (a >= 0) faces[static_cast<std::size_t>(a)] += 1;
    if (b >= 0) faces[static_cast<std::size_t>(b)] += 1;
  };
  const std::size_t sx = 1, sy = d[0], sz = std::size_t{d[0]} * d[1];
  for (std::uint32_t z = 0; z < d[2]; ++z)
    for (std::uint32_t y = 0; y < d[1]; ++y)
      for (std::uint32_t x = 0; x < d[0]; ++x) {
        const std::size_t i = lwv::voxelIndex(d, x, y, z);
        const int c = cls[i];
        if (c >= 0) voxels[static_cast<std::size_t>(c)] += 1;
        if (x + 1 < d[0]) face(c, cls[i + sx]);
        if (y + 1 < d[1]) face(c, cls[i + sy]);
        if (z + 1 < d[2]) face(c, cls[i + sz]);
      }
  const double longest = std::max({1.0, double(d[0]), double(d[1]), double(d[2])});
  std::vector<double> out(centers.size(), 1.0);
  for (std::size_t k = 0; k < centers.size(); ++k)
    out[k] = faces[k] > 0 ? std::clamp(2.0 * voxels[k] / faces[k], 1.0, longest) : longest;
  return out;
}

std::vector<GalleryBump> materialBumps(const lwv::VolumeView& volume, const GalleryOptions& options) {
  const BackgroundRange background = borderBackground(volume);
  GalleryOptions wide = options;
  wide.peaks = options.peaks + 6;  // a pool to choose six distinct images from
  std::vector<double> centers;
  if (background.found) centers.push_back(background.mode);
  for (double p : histogramPeaks(volume, wide)) {
    const bool inBackground = background.found && p > background.lo - options.minSeparation / 2 && p < background.hi + options.minSeparation / 2;
    if (!inBackground) centers.push_back(p);
  }
  std::sort(centers.begin(), centers.end());
  const std::vector<double> thickness = materialThickness(volume, centers, options.bumpWidth);
  const auto colors = distinctColors(centers.size());
  std::vector<GalleryBump> bumps;
  std::size_t colour = 0;
  for (std::size_t k = 0; k < centers.size(); ++k) {
    const bool isBackground = background.found && centers[k] == background.mode;
    GalleryBump b{centers[k], isBackground ? 0.0 : 1.0, isBackground ? std::array<float, 3>{0.6f, 0.6f, 0.6f} : colors[colour++], thickness[k], isBackground};
    bumps.push_back(b);
  }
  return bumps;
}

}  // namespace lwv::kernel
