// One primary ray through the volume: the sampling shared by render() and trace().
//
// Samples sit at the midpoints of segments [t_k, t_k + Δ] from the box entry, the last one
// shortened at the box exit, so that the segment lengths add up exactly to the path length.
// Each sample's opacity is corrected for its segment: α' = 1 − (1 − α)^(ℓ / voxel), with the
// voxel length the smallest spacing. Empty bricks are skipped by jumping to the first segment
// beyond them, so the samples that are taken are the same as without skipping.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <lwv/camera.hpp>
#include <lwv/renderer.hpp>

#include "occupancy_grid.hpp"
#include "transfer_table.hpp"
#include "volume_sampler.hpp"

namespace lwv::cpu {

using namespace lwv::rendering;  // the host code shared with the CUDA renderer

template <typename Real>
struct MarchSample {
  Real scalar, opacity, visibility, depth;
  Real preCorrected;  // opacity corrected for a regular step from the table, or −1
  Rgba4<Real> premultiplied;  // the sample's colour × corrected opacity
  lwv::BranchId branch;
  Real x, y, z;  // index space
};

struct MarchConfig {
  double step = 0.5;            // voxels
  double earlyTermination = 1.0;
  bool skipping = false;
  bool shading = true;
  lwv::LabelMode labelMode = lwv::LabelMode::Nearest;
  lwv::CameraBasis view;  // the camera's axes: eye space for lit-sphere styles
};

template <typename Real>
class RayMarcher {
 public:
  RayMarcher(const SampledVolume& v, const TableCopy& t, const OccupancyGrid& o, const MarchConfig& c)
      : v_(v), t_(t), o_(o), c_(c) {
    voxel_ = std::min({v.spacing[0], v.spacing[1], v.spacing[2]});
    lo_ = lwv::boxLow(v.dims);
    hi_ = lwv::boxHigh(v.dims);
  }

  /// Marches the ray, calling visit(sample) for each sample taken (front to back); returns the
  /// accumulated premultiplied RGBA. visit returns nothing; counts samples in `samples`.
  template <typename Visit>
  Rgba4<Real> march(const lwv::Ray& ray, std::uint64_t& samples, Visit&& visit) const {
    Rgba4<Real> acc;
    Real o[3], d[3];  // index space per world unit of t
    for (int a = 0; a < 3; ++a) {
      o[a] = static_cast<Real>(ray.origin[a] / v_.spacing[a]);
      d[a] = static_cast<Real>(ray.direction[a] / v_.spacing[a]);
    }
    Real tEnter, tExit;
    if (!clip(o, d, tEnter, tExit)) return acc;
    const Real delta = static_cast<Real>(c_.step * voxel_);
    const Real invVoxel = static_cast<Real>(1.0 / voxel_);
    const auto segments = static_cast<std::int64_t>(std::ceil((tExit - tEnter) / delta));
    for (std::int64_t k = 0; k < segments; ++k) {
      const Real t0 = tEnter + static_cast<Real>(k) * delta;
      const Real length = std::min(delta, tExit - t0);
      if (!(length > 0)) break;
      const Real t = t0 + Real(0.5) * length;
      const Real p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
      if (c_.skipping) {
        const Real leave = brickExit(p, o, d);
        if (leave > t) {  // empty brick: resume at the first segment whose midpoint lies beyond it
          const auto next = static_cast<std::int64_t>(std::ceil((leave - tEnter) / delta - Real(0.5)));
          k = std::max(k, next - 1);
          continue;
        }
      }
      ++samples;
      MarchSample<Real> s = classify(p, ray);
      s.depth = t;
      if (!(s.opacity > 0)) {  // transparent: nothing to correct or composite
        s.visibility = 0;
        visit(s);
        continue;
      }
      const Real corrected = s.opacity >= Real(1)                      ? Real(1)
                             : (s.preCorrected >= 0 && length == delta) ? s.preCorrected
                                                                        : Real(1) - std::pow(Real(1) - s.opacity, length * invVoxel);
      const Real scale = s.opacity > 0 ? corrected / s.opacity : Real(0);
      s.premultiplied = {s.premultiplied.r * scale, s.premultiplied.g * scale, s.premultiplied.b * scale, corrected};
      s.opacity = corrected;
      const Real remaining = Real(1) - acc.a;
      s.visibility = corrected * remaining;
      s.depth = t;
      acc.r += remaining * s.premultiplied.r;
      acc.g += remaining * s.premultiplied.g;
      acc.b += remaining * s.premultiplied.b;
      acc.a += remaining * corrected;
      visit(s);
      if (acc.a >= static_cast<Real>(c_.earlyTermination)) break;
    }
    return acc;
  }

 private:
  // Slab clipping against the box in index space.
  bool clip(const Real* o, const Real* d, Real& tEnter, Real& tExit) const {
    tEnter = 0;
    tExit = std::numeric_limits<Real>::max();
    for (int a = 0; a < 3; ++a) {
      const Real lo = static_cast<Real>(lo_[a]), hi = static_cast<Real>(hi_[a]);
      if (std::abs(d[a]) < Real(1e-12)) {
        if (o[a] < lo || o[a] > hi) return false;
        continue;
      }
      Real t1 = (lo - o[a]) / d[a], t2 = (hi - o[a]) / d[a];
      if (t1 > t2) std::swap(t1, t2);
      tEnter = std::max(tEnter, t1);
      tExit = std::min(tExit, t2);
    }
    return tExit > tEnter;
  }

  // If p lies in an empty brick, the ray parameter where it leaves that brick; else −1.
  Real brickExit(const Real* p, const Real* o, const Real* d) const {
    const auto& n = o_.bricks();
    std::int64_t b[3];
    for (int a = 0; a < 3; ++a)
      b[a] = std::min<std::int64_t>(floorNonNegative(p[a] * (Real(1) / OccupancyGrid::kBrick)), n[a] - 1);
    if (o_.occupied(b[0], b[1], b[2])) return Real(-1);
    Real leave = std::numeric_limits<Real>::max();
    for (int a = 0; a < 3; ++a) {
      if (std::abs(d[a]) < Real(1e-12)) continue;
      const Real face = static_cast<Real>((d[a] > 0 ? b[a] + 1 : b[a]) * OccupancyGrid::kBrick);
      leave = std::min(leave, (face - o[a]) / d[a]);
    }
    return leave;
  }

  MarchSample<Real> classify(const Real* p, const lwv::Ray& ray) const {
    MarchSample<Real> s{};
    s.x = p[0];
    s.y = p[1];
    s.z = p[2];
    const Cell<Real> cell(v_, p[0], p[1], p[2]);
    s.scalar = trilinear(v_, cell);
    s.branch = v_.labels.empty() ? lwv::BranchId{0}
                                 : v_.labels[v_.index(nearest(p[0], v_.dims[0]), nearest(p[1], v_.dims[1]),
                                                      nearest(p[2], v_.dims[2]))];
    if (s.scalar < static_cast<Real>(t_.transparentBelow) && c_.labelMode == lwv::LabelMode::Nearest) {
      s.opacity = 0;  // transparent in every branch: no lookup, no shading
      s.preCorrected = 0;
      return s;
    }
    // Colour and opacity from the branch tables (nearest label, or per corner — Weber et al.),
    // with the 2-D widgets over (scalar, property) where the scene has a property.
    const bool widgets = !v_.property.empty() && !t_.widgets.empty();
    const Real property = widgets ? trilinearField(v_.property.data(), cell) : Real(0);
    Rgba4<Real> c;
    Real silhouette = 0;
    if (c_.labelMode == lwv::LabelMode::Nearest || v_.labels.empty()) {
      c = styled(s.branch, s.scalar, widgets, property, silhouette);
    } else {
      c.corrected = 0;
      for (int k = 0; k < 8; ++k) {
        Real sil = 0;
        const Rgba4<Real> e = styled(v_.labels[cell.base + cell.offset(k)], s.scalar, widgets, property, sil);
        const Real w = cell.weight(k);
        c.r += w * e.r * e.a;  // interpolate premultiplied
        c.g += w * e.g * e.a;
        c.b += w * e.b * e.a;
        c.a += w * e.a;
        c.corrected = e.corrected < 0 ? Real(-1) : (c.corrected < 0 ? c.corrected : c.corrected + w * e.corrected);
        silhouette += w * sil;
      }
      if (c.a > 0) {
        c.r /= c.a;
        c.g /= c.a;
        c.b /= c.a;
      }
      c.brightness = t_.brightness.empty() ? Real(1) : static_cast<Real>(t_.brightness[std::min<std::size_t>(s.branch, t_.rows - 1)]);
    }
    if (c.a > 0 && c_.shading) shade(p, cell, ray, c, silhouette, t_.litSphereOf(s.branch));
    s.opacity = std::clamp<Real>(c.a, 0, 1);
    // Silhouettes and lit-sphere maps change the opacity after the lookup: correct it afresh.
    const bool styled = c_.shading && t_.litSphereOf(s.branch) >= 0;
    s.preCorrected = silhouette > 0 || styled ? Real(-1) : c.corrected;
    s.premultiplied = {c.r * s.opacity, c.g * s.opacity, c.b * s.opacity, s.opacity};
    return s;
  }

  // floor(max(x, 0)) by truncation: std::floor is a library call on baseline x86-64 (no SSE4.1).
  static std::int64_t floorNonNegative(Real x) { return x > 0 ? static_cast<std::int64_t>(x) : 0; }

  static std::int64_t nearest(Real p, std::uint32_t n) {
    return std::min<std::int64_t>(floorNonNegative(p + Real(0.5)), n - 1);
  }

  // The branch's table entry (its style already applied), its 2-D widgets, and its silhouette strength.
  Rgba4<Real> styled(lwv::BranchId branch, Real value, bool widgets, Real property, Real& silhouette) const {
    const std::size_t row = std::min<std::size_t>(branch, t_.rows - 1);
    silhouette = static_cast<Real>(std::clamp(t_.styles[row].silhouette, 0.f, 1.f));
    Rgba4<Real> c = t_.lookup<Real>(branch, value);
    if (widgets) t_.blendWidgets(branch, value, property, c);
    return c;
  }

  void shade(const Real* p, const Cell<Real>& cell, const lwv::Ray& ray, Rgba4<Real>& c, Real silhouette, std::int32_t style) const {
    const auto g = v_.gradients.empty() ? sampleGradient<Real>(v_, p[0], p[1], p[2]) : interpolatedGradient(v_, cell);
    Real n[3];
    for (int a = 0; a < 3; ++a) n[a] = g[a] / static_cast<Real>(v_.spacing[a]);  // per world unit
    const Real length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > static_cast<Real>(lwv::ShadingModel::minGradient))) return;  // no normal: unshaded
    if (style >= 0) return styleShade(n, length, c, style);
    Real ndotv = 0;
    for (int a = 0; a < 3; ++a) ndotv += (n[a] / length) * static_cast<Real>(-ray.direction[a]);
    ndotv = std::min<Real>(1, std::abs(ndotv));  // two-sided; headlight: light = view direction
    using M = lwv::ShadingModel;
    const Real diffuse = static_cast<Real>(M::ambient) + static_cast<Real>(M::diffuse) * ndotv;
    static_assert(M::shininess == 32.0, "the specular power is computed by five squarings");
    Real power = ndotv;
    for (int i = 0; i < 5; ++i) power *= power;
    const Real specular = static_cast<Real>(M::specular) * power;
    const Real edge = (1 - ndotv) * (1 - ndotv);
    const Real darken = 1 - silhouette * edge;
    c.r = std::min<Real>(1, (c.r * diffuse + specular) * darken);
    c.g = std::min<Real>(1, (c.g * diffuse + specular) * darken);
    c.b = std::min<Real>(1, (c.b * diffuse + specular) * darken);
    c.a = std::min<Real>(1, c.a * (1 + static_cast<Real>(M::silhouetteOpacityGain) * silhouette * edge));
  }

  // Lit-sphere style: the map at the eye-space normal (turned toward the viewer) gives the colour
  // (times the branch's brightness, already in the table colour's place) and scales the opacity.
  void styleShade(const Real* n, Real length, Rgba4<Real>& c, std::int32_t style) const {
    Real e[3] = {0, 0, 0};
    const lwv::Vec3* axes[3] = {&c_.view.right, &c_.view.up, &c_.view.forward};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) e[k] += (n[a] / length) * static_cast<Real>((*axes[k])[static_cast<std::size_t>(a)]);
    if (-e[2] < 0) e[0] = -e[0], e[1] = -e[1];  // eye z = −forward; two-sided: face the viewer
    const auto m = t_.sphereMapAt<Real>(style, e[0], e[1]);
    const Real bright = c.brightness;
    c.r = std::min<Real>(1, m[0] * bright);
    c.g = std::min<Real>(1, m[1] * bright);
    c.b = std::min<Real>(1, m[2] * bright);
    c.a = c.a * m[3];
  }

  const SampledVolume& v_;
  const TableCopy& t_;
  const OccupancyGrid& o_;
  MarchConfig c_;
  double voxel_;
  std::array<double, 3> lo_, hi_;
};

}  // namespace lwv::cpu
