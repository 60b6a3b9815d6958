// lwv SDK — two-dimensional transfer functions: classification widgets over (intensity, a second
// per-voxel property such as the 3-D SUSAN response or the gradient magnitude), after the IS
// paper. Widgets add to the local (per-branch) 1-D tables; each may be confined to branches.
//
// Both axes are normalized to [0,1]: intensity over the volume's value range (as the 1-D tables),
// the property as its byte value / 255 (the kernel quantizes it over [0, its maximum]).
//
// Blending (every renderer does exactly this, per sample, before shading): with the 1-D table's
// colour c and opacity a, and each widget k that applies to the sample's branch, of colour c_k,
// opacity o_k and weight w_k = widgetWeight(k, intensity, property), a_k = w_k · o_k:
//   a' = 1 − (1 − a) · Π (1 − a_k),   c' = (a · c + Σ a_k · c_k) / (a + Σ a_k)   (c' = c if all are 0).
// The weight is 1 inside (edges included) and ramps to 0 over kWidgetEdge outside them, so that the last
// bit of a sample's interpolated value cannot switch a whole sample on or off (and renderers
// whose arithmetic rounds differently agree).
// The branch's style (brightness, hidden, ghost) applies to widgets as to its table.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <lwv/branch.hpp>
#include <lwv/host_device.hpp>

namespace lwv {

struct TransferWidget2D {
  enum class Shape : std::uint8_t { Rectangle = 0, Trapezoid = 1 };
  Shape shape = Shape::Rectangle;
  float x0 = 0.f, x1 = 1.f;        ///< intensity interval at the property's lower edge y0
  float topX0 = 0.f, topX1 = 1.f;  ///< trapezoid: intensity interval at the upper edge y1 (rectangle: unused)
  float y0 = 0.f, y1 = 1.f;        ///< property interval
  std::array<float, 3> color{1.f, 1.f, 1.f};  ///< linear RGB, [0,1]
  float opacity = 1.f;             ///< per voxel of path length, [0,1]
  std::vector<BranchId> branches;  ///< the branches it applies to; empty = every branch
};

/// Width of the ramp at a widget's edges: a quarter of a bin of the 256-bin axes.
inline constexpr float kWidgetEdge = 1.f / 1024.f;

/// widgetWeight on the widget's shape alone (a trapezoid's top at y1), for renderers that pack
/// their widgets (a CUDA renderer's device code calls this very function).
LWV_HOST_DEVICE inline float widgetShapeWeight(bool trapezoid, float x0, float x1, float topX0, float topX1, float y0, float y1,
                                               float x, float y) {
  const float t = trapezoid && y1 > y0 ? (y - y0) / (y1 - y0) : 0.f;
  const float lo = x0 + t * (topX0 - x0), hi = x1 + t * (topX1 - x1);
  const float wx = ((x - lo < hi - x ? x - lo : hi - x) + kWidgetEdge) / kWidgetEdge;
  const float wy = ((y - y0 < y1 - y ? y - y0 : y1 - y) + kWidgetEdge) / kWidgetEdge;
  const float cx = wx < 0.f ? 0.f : (wx > 1.f ? 1.f : wx), cy = wy < 0.f ? 0.f : (wy > 1.f ? 1.f : wy);
  return cx * cy;
}

/// The widget's weight at (x, y): 1 inside (edges included), ramping linearly to 0 over
/// kWidgetEdge outside each edge, 0 beyond. A trapezoid's intensity interval goes linearly from [x0, x1] at y0 to
/// [topX0, topX1] at y1.
inline float widgetWeight(const TransferWidget2D& w, float x, float y) {
  return widgetShapeWeight(w.shape == TransferWidget2D::Shape::Trapezoid, w.x0, w.x1, w.topX0, w.topX1, w.y0, w.y1, x, y);
}

/// At most kMaxWidgets2D widgets (renderers keep one bit per widget and branch).
inline constexpr std::size_t kMaxWidgets2D = 32;

struct TransferFunction2D {
  std::vector<TransferWidget2D> widgets;
  bool empty() const { return widgets.empty(); }
};

}  // namespace lwv
