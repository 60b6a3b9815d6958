// lwv SDK — two-dimensional transfer functions: classification widgets over (intensity, a second
// per-voxel property such as the 3-D SUSAN response or the gradient magnitude), after the IS
// paper. Widgets add to the local (per-branch) 1-D tables; each may be confined to branches.
//
// Both axes are normalized to [0,1]: intensity over the volume's value range (as the 1-D tables),
// the property as its byte value / 255 (the kernel quantizes it over [0, its maximum]).
//
// Blending (every renderer does exactly this, per sample, before shading): with the 1-D table's
// colour c and opacity a, and each widget k that applies to the sample's branch and contains
// (intensity, property), of colour c_k and opacity a_k:
//   a' = 1 − (1 − a) · Π (1 − a_k),   c' = (a · c + Σ a_k · c_k) / (a + Σ a_k)   (c' = c if all are 0).
// The branch's style (brightness, hidden, ghost) applies to widgets as to its table.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <lwv/branch.hpp>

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

/// Whether (x, y) lies in the widget (edges included). A trapezoid's intensity interval goes
/// linearly from [x0, x1] at y0 to [topX0, topX1] at y1.
inline bool insideWidget(const TransferWidget2D& w, float x, float y) {
  if (!(y >= w.y0 && y <= w.y1)) return false;
  if (w.shape == TransferWidget2D::Shape::Rectangle) return x >= w.x0 && x <= w.x1;
  const float t = w.y1 > w.y0 ? (y - w.y0) / (w.y1 - w.y0) : 0.f;
  return x >= w.x0 + t * (w.topX0 - w.x0) && x <= w.x1 + t * (w.topX1 - w.x1);
}

/// At most kMaxWidgets2D widgets (renderers keep one bit per widget and branch).
inline constexpr std::size_t kMaxWidgets2D = 32;

struct TransferFunction2D {
  std::vector<TransferWidget2D> widgets;
  bool empty() const { return widgets.empty(); }
};

}  // namespace lwv
