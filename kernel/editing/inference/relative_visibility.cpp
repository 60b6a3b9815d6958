#include "editing/inference/relative_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lwv::kernel {

std::vector<double> visibilityHistogram(const std::vector<lwv::RayTrace>& traces, std::size_t bins) {
  std::vector<double> h(bins, 0.0);
  for (const auto& t : traces)
    for (const auto& s : t.samples)
      h[std::min(bins - 1, static_cast<std::size_t>(std::clamp(s.scalar, 0.f, 1.f) * static_cast<float>(bins)))] += s.visibility;
  const double total = std::accumulate(h.begin(), h.end(), 0.0);
  if (total > 0)
    for (auto& v : h) v /= total;
  return h;
}

std::vector<float> relativeVisibility(const std::vector<double>& local, const std::vector<double>& global, double sigma) {
  const std::size_t n = local.size();
  std::vector<double> hr(n);
  for (std::size_t i = 0; i < n; ++i) hr[i] = local[i] - (i < global.size() ? global[i] : 0.0);
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> kernel(2 * radius + 1);
  for (int k = -radius; k <= radius; ++k) kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  std::vector<double> hg(n, 0.0);
  double peak = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0, weight = 0;
    for (int k = -radius; k <= radius; ++k) {
      const long j = static_cast<long>(i) + k;
      if (j < 0 || j >= static_cast<long>(n)) continue;  // the kernel is renormalized at the ends
      sum += kernel[k + radius] * hr[static_cast<std::size_t>(j)];
      weight += kernel[k + radius];
    }
    hg[i] = sum / weight;
    peak = std::max(peak, std::abs(hg[i]));
  }
  std::vector<float> out(n, 0.f);
  if (peak > 1e-12)
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<float>(hg[i] / peak);
  return out;
}

void blendColorByRelativeVisibility(lwv::Rgba* row, const std::vector<float>& hg, const std::array<float, 3>& c, double rate) {
  for (std::size_t i = 0; i < hg.size(); ++i) {
    if (!(hg[i] > 0)) continue;
    const float w = static_cast<float>(std::clamp(rate, 0.0, 1.0)) * hg[i];
    row[i].r += w * (c[0] - row[i].r);
    row[i].g += w * (c[1] - row[i].g);
    row[i].b += w * (c[2] - row[i].b);
  }
}

void blendAlphaByRelativeVisibility(lwv::Rgba* row, const std::vector<float>& hg, double rate) {
  for (std::size_t i = 0; i < hg.size(); ++i) {
    const float w = static_cast<float>(std::clamp(rate, 0.0, 1.0)) * hg[i];
    row[i].a = std::clamp(w > 0 ? row[i].a + w * (1.f - row[i].a) : row[i].a - w * (0.f - row[i].a), 0.f, 1.f);
  }
}

TransferFunctionComponent componentFrom(const std::vector<float>& hg, const std::array<float, 3>& color, double weight) {
  TransferFunctionComponent c;
  c.values.resize(hg.size());
  for (std::size_t i = 0; i < hg.size(); ++i) c.values[i] = std::max(hg[i], 0.f);
  c.color = color;
  c.weight = std::max(0.0, weight);
  return c;
}

void mergeComponents(const std::vector<TransferFunctionComponent>& components, ComponentColors colors, lwv::Rgba* row,
                     std::size_t bins) {
  for (std::size_t i = 0; i < bins; ++i) {
    double a = 0, r = 0, g = 0, b = 0, best = 0;
    for (const auto& c : components) {
      const double wf = i < c.values.size() ? c.weight * c.values[i] : 0.0;
      a += wf;
      r += wf * c.color[0], g += wf * c.color[1], b += wf * c.color[2];
      if (colors == ComponentColors::Dominant && wf > best) {
        best = wf;
        row[i].r = c.color[0], row[i].g = c.color[1], row[i].b = c.color[2];
      }
    }
    if (colors == ComponentColors::Blend && a > 0) {
      row[i].r = static_cast<float>(r / a), row[i].g = static_cast<float>(g / a), row[i].b = static_cast<float>(b / a);
    }
    row[i].a = static_cast<float>(std::clamp(a, 0.0, 1.0));
  }
}

}  // namespace lwv::kernel
