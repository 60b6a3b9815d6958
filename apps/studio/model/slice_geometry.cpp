#include "model/slice_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "editing/annotations.hpp"

namespace lwv::studio {

QString sliceAxisName(SliceAxis axis) {
  switch (axis) {
    case SliceAxis::Axial: return QStringLiteral("Axial");
    case SliceAxis::Coronal: return QStringLiteral("Coronal");
    case SliceAxis::Sagittal: return QStringLiteral("Sagittal");
  }
  return {};
}

std::array<int, 3> SliceGeometry::voxelAt(int column, int row, int index) const {
  std::array<int, 3> v{};
  v[static_cast<std::size_t>(uAxis)] = uFlip ? width - 1 - column : column;
  v[static_cast<std::size_t>(vAxis)] = vFlip ? height - 1 - row : row;
  v[static_cast<std::size_t>(nAxis)] = index;
  return v;
}

std::array<int, 2> SliceGeometry::pixelOf(const std::array<int, 3>& voxel) const {
  const int u = voxel[static_cast<std::size_t>(uAxis)], v = voxel[static_cast<std::size_t>(vAxis)];
  return {uFlip ? width - 1 - u : u, vFlip ? height - 1 - v : v};
}

SliceGeometry sliceGeometry(SliceAxis axis, const lwv::Dims& dims, const std::array<double, 3>& spacing,
                            const kernel::Orientation& orientation) {
  // Which index axis points most along each patient axis (L, P, S), and which way: the largest
  // components first, so that an oblique grid still gives each patient axis one index axis.
  std::array<int, 3> indexOf{-1, -1, -1};
  std::array<int, 3> sign{1, 1, 1};
  std::array<bool, 3> taken{false, false, false};
  for (int round = 0; round < 3; ++round) {
    double best = -1;
    int bestAxis = 0, bestPatient = 0;
    for (int a = 0; a < 3; ++a) {
      if (taken[static_cast<std::size_t>(a)]) continue;
      const auto d = orientation.axis(a);
      for (int p = 0; p < 3; ++p)
        if (indexOf[static_cast<std::size_t>(p)] < 0 && std::abs(d[static_cast<std::size_t>(p)]) > best)
          best = std::abs(d[static_cast<std::size_t>(p)]), bestAxis = a, bestPatient = p;
    }
    taken[static_cast<std::size_t>(bestAxis)] = true;
    indexOf[static_cast<std::size_t>(bestPatient)] = bestAxis;
    sign[static_cast<std::size_t>(bestPatient)] = orientation.axis(bestAxis)[static_cast<std::size_t>(bestPatient)] < 0 ? -1 : 1;
  }
  // The screen's right and down as patient directions (LPS: +0 left, +1 posterior, +2 superior).
  struct Screen {
    int rightAxis, rightSign, downAxis, downSign, normalAxis;
  };
  const Screen screen = axis == SliceAxis::Axial     ? Screen{0, +1, 1, +1, 2}   // right: L, down: P
                        : axis == SliceAxis::Coronal ? Screen{0, +1, 2, -1, 1}   // right: L, down: I
                                                     : Screen{1, -1, 2, -1, 0};  // right: A, down: I
  SliceGeometry g;
  g.uAxis = indexOf[static_cast<std::size_t>(screen.rightAxis)];
  g.vAxis = indexOf[static_cast<std::size_t>(screen.downAxis)];
  g.nAxis = indexOf[static_cast<std::size_t>(screen.normalAxis)];
  g.uFlip = sign[static_cast<std::size_t>(screen.rightAxis)] != screen.rightSign;
  g.vFlip = sign[static_cast<std::size_t>(screen.downAxis)] != screen.downSign;
  g.width = static_cast<int>(dims[static_cast<std::size_t>(g.uAxis)]);
  g.height = static_cast<int>(dims[static_cast<std::size_t>(g.vAxis)]);
  g.depth = static_cast<int>(dims[static_cast<std::size_t>(g.nAxis)]);
  g.pixelWidth = spacing[static_cast<std::size_t>(g.uAxis)];
  g.pixelHeight = spacing[static_cast<std::size_t>(g.vAxis)];
  return g;
}

double greyOf(double value, const WindowLevel& wl) {
  const double w = wl.window > 0 ? wl.window : 1e-12;
  return std::clamp((value - (wl.level - 0.5 * w)) / w, 0.0, 1.0);
}

WindowLevel fullRange(double minValue, double maxValue) {
  const double span = maxValue - minValue;
  return {span > 0 ? span : 1.0, 0.5 * (minValue + maxValue)};
}

WindowLevel dragged(const WindowLevel& start, double dx, double dy, double range) {
  const double r = range > 0 ? range : 1.0, perPixel = r / 256.0;
  return {std::max(r / 1000.0, start.window + dx * perPixel), start.level - dy * perPixel};
}

std::vector<WindowPreset> windowPresets(double minValue, double maxValue) {
  std::vector<WindowPreset> out{{QStringLiteral("Full range"), fullRange(minValue, maxValue)}};
  if (minValue <= -500 && maxValue >= 300) {
    out.push_back({QStringLiteral("CT abdomen"), {350, 40}});
    out.push_back({QStringLiteral("CT bone"), {1000, 400}});
    out.push_back({QStringLiteral("CT brain"), {100, 50}});
    out.push_back({QStringLiteral("CT lung"), {1400, -500}});
  }
  return out;
}

OverlayColour overlayColour(const lwv::TransferFunctionTable& table, lwv::BranchId branch) {
  OverlayColour c;
  if (branch >= table.rows()) return c;
  double r = 0, g = 0, b = 0, weight = 0;
  for (std::size_t i = 0; i < table.bins(); ++i) {
    const auto& e = table.at(branch, i);
    r += e.a * e.r, g += e.a * e.g, b += e.a * e.b, weight += e.a;
  }
  if (!(weight > 0)) return c;
  c.rgb = {static_cast<float>(r / weight), static_cast<float>(g / weight), static_cast<float>(b / weight)};
  c.shown = !table.style(branch).hidden;
  return c;
}

std::vector<OverlayColour> overlayColours(const lwv::TransferFunctionTable& table) {
  std::vector<OverlayColour> out(table.rows());
  for (std::size_t b = 0; b < table.rows(); ++b) out[b] = overlayColour(table, static_cast<lwv::BranchId>(b));
  return out;
}

QImage sliceImage(const lwv::VolumeView& volume, const lwv::LabelView& labels, const std::vector<OverlayColour>& colours,
                  const SliceGeometry& g, int index, const SliceStyle& style) {
  QImage image(std::max(1, g.width), std::max(1, g.height), QImage::Format_RGB32);
  image.fill(Qt::black);
  if (g.width <= 0 || g.height <= 0 || index < 0 || index >= g.depth || !volume.data) return image;
  const bool overlay = style.overlayOpacity > 0 && labels.data && labels.size() == volume.size();
  const float a = std::clamp(style.overlayOpacity, 0.f, 1.f), border = std::min(1.f, 2.f * a);
  // The voxel of pixel (0,0) and the steps to the next column and row, in the x-fastest order.
  const std::array<std::int64_t, 3> stride{1, static_cast<std::int64_t>(volume.dims[0]),
                                           static_cast<std::int64_t>(volume.dims[0]) * volume.dims[1]};
  const auto origin = g.voxelAt(0, 0, index);
  const std::int64_t start = origin[0] * stride[0] + origin[1] * stride[1] + origin[2] * stride[2];
  const std::int64_t du = (g.uFlip ? -1 : 1) * stride[static_cast<std::size_t>(g.uAxis)];
  const std::int64_t dv = (g.vFlip ? -1 : 1) * stride[static_cast<std::size_t>(g.vAxis)];
  const std::size_t branches = colours.size();
  for (int row = 0; row < g.height; ++row) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(row));
    const std::int64_t rowStart = start + row * dv;
    for (int column = 0; column < g.width; ++column) {
      const auto i = static_cast<std::size_t>(rowStart + column * du);
      const double grey = greyOf(volume.valueAt(i), style.windowLevel);
      double r = grey, gr = grey, b = grey;
      if (overlay) {
        const lwv::BranchId label = labels.data[i];
        if (label < branches && colours[label].shown) {
          // A border: the voxel left of or above this one (on the screen) has another label.
          const bool edge = (column > 0 && labels.data[static_cast<std::size_t>(static_cast<std::int64_t>(i) - du)] != label) ||
                            (row > 0 && labels.data[static_cast<std::size_t>(static_cast<std::int64_t>(i) - dv)] != label);
          const double w = edge ? border : a;
          const auto& c = colours[label].rgb;
          r = grey * (1 - w) + c[0] * w, gr = grey * (1 - w) + c[1] * w, b = grey * (1 - w) + c[2] * w;
        }
      }
      line[column] = qRgb(toByte(r), toByte(gr), toByte(b));
    }
  }
  return image;
}

std::optional<std::array<int, 3>> voxelUnder(const std::vector<lwv::RayTrace>& traces, const lwv::Dims& dims) {
  const auto anchor = kernel::anchorUnder(traces);
  if (!anchor) return std::nullopt;
  std::array<int, 3> v{};
  for (std::size_t a = 0; a < 3; ++a)
    v[a] = static_cast<int>(std::clamp(std::lround((*anchor)[a]), 0L, static_cast<long>(dims[a]) - 1));
  return v;
}

}  // namespace lwv::studio
