#include "editing/gallery/design_gallery.hpp"

#include <algorithm>
#include <cmath>

#include "core/volume/volume.hpp"

namespace lwv::kernel {

namespace {

// Six colours that tell the bumps apart.
constexpr std::array<std::array<float, 3>, 6> kColors{{{0.90f, 0.30f, 0.20f},
                                                        {0.20f, 0.55f, 0.95f},
                                                        {0.95f, 0.80f, 0.20f},
                                                        {0.30f, 0.80f, 0.40f},
                                                        {0.70f, 0.40f, 0.90f},
                                                        {0.95f, 0.55f, 0.20f}}};

}  // namespace

double opacityPerVoxel(double height, double thickness) {
  const double h = std::clamp(height, 0.0, 1.0);
  if (h >= 1.0) return 1.0;
  return 1.0 - std::pow(1.0 - h, 1.0 / std::max(1.0, thickness));
}

std::vector<std::array<float, 3>> distinctColors(std::size_t count) {
  std::vector<std::array<float, 3>> out(kColors.begin(), kColors.begin() + static_cast<long>(std::min(count, kColors.size())));
  // Beyond six: hues by the golden angle, so neighbours in the list stay far apart on the wheel.
  for (std::size_t i = out.size(); i < count; ++i) {
    const double hue = std::fmod(0.13 + 0.618034 * static_cast<double>(i), 1.0) * 6.0;
    const double f = hue - std::floor(hue);
    const float hi = 0.95f, lo = 0.25f, up = static_cast<float>(lo + (hi - lo) * f), down = static_cast<float>(hi - (hi - lo) * f);
    switch (static_cast<int>(hue)) {
      case 0: out.push_back({hi, up, lo}); break;
      case 1: out.push_back({down, hi, lo}); break;
      case 2: out.push_back({lo, hi, up}); break;
      case 3: out.push_back({lo, down, hi}); break;
      case 4: out.push_back({up, lo, hi}); break;
      default: out.push_back({hi, lo, down}); break;
    }
  }
  return out;
}

std::vector<double> histogramPeaks(const lwv::VolumeView& volume, const GalleryOptions& options) {
  constexpr int kBins = 256;
  const std::vector<std::uint64_t> counts = valueHistogram(volume, kBins);
  const std::vector<double> h(counts.begin(), counts.end());
  std::vector<double> smooth(kBins, 0.0);
  for (int i = 0; i < kBins; ++i)
    smooth[static_cast<std::size_t>(i)] = (h[static_cast<std::size_t>(std::max(0, i - 1))] + 2 * h[static_cast<std::size_t>(i)] +
                                           h[static_cast<std::size_t>(std::min(kBins - 1, i + 1))]) / 4.0;
  std::vector<std::pair<double, int>> maxima;  // (height, bin)
  for (int i = 0; i < kBins; ++i) {
    const double left = i > 0 ? smooth[static_cast<std::size_t>(i - 1)] : -1, right = i + 1 < kBins ? smooth[static_cast<std::size_t>(i + 1)] : -1;
    const double v = smooth[static_cast<std::size_t>(i)];
    if (v > 0 && v > left && v >= right) maxima.emplace_back(v, i);
  }
  std::sort(maxima.begin(), maxima.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  std::vector<double> peaks;
  for (const auto& [height, bin] : maxima) {
    const double at = (bin + 0.5) / kBins;
    if (std::any_of(peaks.begin(), peaks.end(), [&](double p) { return std::abs(p - at) < options.minSeparation; })) continue;
    peaks.push_back(at);
    if (peaks.size() == options.peaks) break;
  }
  std::sort(peaks.begin(), peaks.end());
  return peaks;
}

std::vector<GalleryBump> bumpsAt(const std::vector<double>& peaks) {
  std::vector<GalleryBump> out;
  for (std::size_t i = 0; i < peaks.size(); ++i) out.push_back({peaks[i], 1.0, kColors[i % kColors.size()]});
  return out;
}

TransferFunctionSpec specOf(const std::vector<GalleryBump>& unsorted, const GalleryOptions& options) {
  std::vector<GalleryBump> bumps = unsorted;
  std::sort(bumps.begin(), bumps.end(), [](const auto& a, const auto& b) { return a.center < b.center; });
  TransferFunctionSpec spec;
  auto add = [&](double v, const std::array<float, 3>& c, double a) {
    v = std::clamp(v, 0.0, 1.0);
    if (!spec.points.empty() && v < spec.points.back()[0]) v = spec.points.back()[0];  // keep ascending at the ends
    spec.points.push_back({static_cast<float>(v), c[0], c[1], c[2], static_cast<float>(std::clamp(a, 0.0, 1.0))});
  };
  const double half = options.bumpWidth / 2, top = options.bumpWidth / 4;
  if (bumps.empty() || bumps.front().center - half > 0) add(0.0, bumps.empty() ? std::array<float, 3>{0, 0, 0} : bumps.front().color, 0.0);
  for (const auto& b : bumps) {
    add(b.center - half, b.color, 0.0);
    const double alpha = opacityPerVoxel(b.height, b.thickness);
    add(b.center - top, b.color, alpha);
    add(b.center + top, b.color, alpha);
    add(b.center + half, b.color, 0.0);
  }
  if (bumps.empty() || bumps.back().center + half < 1) add(1.0, bumps.empty() ? std::array<float, 3>{0, 0, 0} : bumps.back().color, 0.0);
  return spec;
}

std::vector<std::vector<GalleryBump>> firstCandidates(const std::vector<GalleryBump>& bumps, const GalleryOptions& options) {
  std::vector<std::vector<GalleryBump>> out;
  for (std::size_t i = 0; i < bumps.size(); ++i) {
    auto c = bumps;
    c[i].height = options.lowered;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::vector<GalleryBump>> refineCandidates(const std::vector<GalleryBump>& chosen, std::size_t bump,
                                                       const GalleryOptions& options) {
  std::vector<std::vector<GalleryBump>> out;
  if (bump >= chosen.size()) return out;
  for (int j = 0; j < 6; ++j) {
    auto c = chosen;
    c[bump].height = std::max(0.0, 1.0 - j * options.heightStep);
    out.push_back(std::move(c));
  }
  return out;
}

double imageRmse(const lwv::Image& a, const lwv::Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.empty()) return 1.0;
  double sum = 0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = a.rgba[i * 4 + c] - b.rgba[i * 4 + c];
      sum += d * d;
    }
  return std::sqrt(sum / static_cast<double>(3 * n));
}

double greyRmse(const lwv::Image& a, const lwv::Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.empty()) return 1.0;
  double sum = 0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = &a.rgba[i * 4];
    const float* q = &b.rgba[i * 4];
    const double d = 0.2126 * (p[0] - q[0]) + 0.7152 * (p[1] - q[1]) + 0.0722 * (p[2] - q[2]);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

ProgressiveResult renderProgressively(RendererSession& renderer, double rmseThreshold) {
  // Coarse to fine: a quarter of the resolution at a 2-voxel step, up to the full image at half a voxel.
  constexpr std::array<std::pair<double, double>, 4> kLevels{{{0.25, 2.0}, {0.5, 1.0}, {1.0, 0.5}, {1.0, 0.25}}};
  const lwv::Camera camera = renderer.camera();
  const lwv::Viewport viewport = renderer.viewport();
  const lwv::RenderSettings base = renderer.settings();
  ProgressiveResult result;
  for (const auto& [scale, step] : kLevels) {
    lwv::RenderSettings s = base;
    s.imageScale = scale, s.step = step;
    renderer.setView(camera, viewport, s);
    lwv::Image frame = renderer.render();
    ++result.frames;
    if (result.frames > 1) result.lastRmse = greyRmse(frame, result.image);
    result.image = std::move(frame);
    if (result.frames > 1 && result.lastRmse < rmseThreshold) break;
  }
  renderer.setView(camera, viewport, base);
  return result;
}

}  // namespace lwv::kernel
