// How a sample's colour is made from the tables — host and device: the 2-D widgets blended over
// a table entry (the rule of lwv/transfer_function_2d.hpp), and classified interpolation across
// branches (Weber et al.: the 8 corners classified with their own branches' tables, RGBA
// interpolated premultiplied).
#pragma once

#include "host_device.hpp"
#include "rgba.hpp"

namespace lwv::rendering {

/// The widgets that contain a sample, blended over its table entry one by one:
///   a' = 1 − (1 − a) · Π (1 − a_k),   c' = (a · c + Σ a_k · c_k) / (a + Σ a_k).
template <typename Real>
struct WidgetBlend {
  Real transmit, total, r, g, b;
  bool any = false;

  LWV_HOST_DEVICE LWV_MARCH_INLINE explicit WidgetBlend(const Rgba4<Real>& c) : transmit(1 - c.a), total(c.a), r(c.a * c.r), g(c.a * c.g), b(c.a * c.b) {}

  /// One widget of weight `weight` (> 0) at the sample: its opacity times the row's opacity
  /// factor `keep`, its colour times the row's brightness.
  LWV_HOST_DEVICE LWV_MARCH_INLINE void add(float weight, float opacity, float keep, const float* colour, Real brightness) {
    const Real a = static_cast<Real>(weight * hd::clampTo(opacity, 0.f, 1.f) * keep);
    transmit *= 1 - a;
    total += a;
    r += a * hd::minOf<Real>(1, static_cast<Real>(colour[0]) * brightness);
    g += a * hd::minOf<Real>(1, static_cast<Real>(colour[1]) * brightness);
    b += a * hd::minOf<Real>(1, static_cast<Real>(colour[2]) * brightness);
    any = true;
  }

  /// The blend into c; false (c unchanged) if no widget was added. The table's pre-corrected
  /// opacity no longer applies to the result.
  LWV_HOST_DEVICE LWV_MARCH_INLINE bool finish(Rgba4<Real>& c) const {
    if (!any) return false;
    if (total > 0) c.r = r / total, c.g = g / total, c.b = b / total;
    c.a = 1 - transmit;
    c.corrected = -1;
    return true;
  }
};

/// Classified interpolation: corner entry e of weight w added to the sum c (start from a c with
/// everything 0, corrected included). The sum's pre-corrected opacity is known only if every
/// corner's is.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void addCorner(Rgba4<Real>& c, const Rgba4<Real>& e, Real w) {
  c.r += w * e.r * e.a;
  c.g += w * e.g * e.a;
  c.b += w * e.b * e.a;
  c.a += w * e.a;
  c.corrected = e.corrected < 0 ? Real(-1) : (c.corrected < 0 ? c.corrected : c.corrected + w * e.corrected);
}

/// The corners' sum back to straight colour.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void finishCorners(Rgba4<Real>& c) {
  if (c.a > 0) {
    c.r /= c.a;
    c.g /= c.a;
    c.b /= c.a;
  }
}

}  // namespace lwv::rendering
