// Shading of a classified sample — host and device: Blinn–Phong with a headlight and the
// silhouette term (lwv::ShadingModel), and lit-sphere styles (a map looked up at the eye-space
// normal). Normals are gradients per world unit, with their length.
#pragma once

#include "host_device.hpp"
#include "rgba.hpp"

namespace lwv::rendering {

/// The normal per world unit from a gradient in index space (per voxel step), and its length;
/// false where it is too short to give one.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE bool worldNormal(const Real* gradient, const Real* invSpacing, Real* n, Real& length) {
  for (int a = 0; a < 3; ++a) n[a] = gradient[a] * invSpacing[a];
  length = hd::squareRoot(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return length > static_cast<Real>(lwv::ShadingModel::minGradient);
}

/// Blinn–Phong with the light at the eye (two-sided), darkening and thickening silhouettes by
/// `silhouette` ∈ [0,1]; `voxel` is the voxel length (the edge term reads the gradient per voxel).
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void phongShade(const Real* n, Real length, const Real* toEye, Real silhouette, Real voxel, Rgba4<Real>& c) {
  Real ndotv = (n[0] * toEye[0] + n[1] * toEye[1] + n[2] * toEye[2]) / length;
  ndotv = hd::minOf<Real>(1, hd::absOf(ndotv));
  using M = lwv::ShadingModel;
  const Real diffuse = static_cast<Real>(M::ambient) + static_cast<Real>(M::diffuse) * ndotv;
  static_assert(M::shininess == 32.0, "the specular power is computed by five squarings");
  Real power = ndotv;
  for (int i = 0; i < 5; ++i) power *= power;
  const Real specular = static_cast<Real>(M::specular) * power;
  if (!(silhouette > 0)) {  // most samples
    c.r = hd::minOf<Real>(1, c.r * diffuse + specular);
    c.g = hd::minOf<Real>(1, c.g * diffuse + specular);
    c.b = hd::minOf<Real>(1, c.b * diffuse + specular);
    return;
  }
  const Real edge = M::silhouetteEdge<Real>(ndotv, length * voxel);
  const Real darken = 1 - silhouette * edge;
  c.r = hd::minOf<Real>(1, (c.r * diffuse + specular) * darken);
  c.g = hd::minOf<Real>(1, (c.g * diffuse + specular) * darken);
  c.b = hd::minOf<Real>(1, (c.b * diffuse + specular) * darken);
  c.a = hd::minOf<Real>(1, c.a * (1 + static_cast<Real>(M::silhouetteOpacityGain) * silhouette * edge));
}

/// The unit normal's x and y in eye space (camera axes right, up, forward), turned to face the
/// viewer (two-sided: eye z is −forward).
template <typename Real, typename Axis>
LWV_HOST_DEVICE LWV_MARCH_INLINE void eyeSpaceNormal(const Real* n, Real length, const Axis& right, const Axis& up, const Axis& forward,
                                           Real& ex, Real& ey) {
  Real e[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) e[0] += (n[a] / length) * static_cast<Real>(right[a]);
  for (int a = 0; a < 3; ++a) e[1] += (n[a] / length) * static_cast<Real>(up[a]);
  for (int a = 0; a < 3; ++a) e[2] += (n[a] / length) * static_cast<Real>(forward[a]);
  if (-e[2] < 0) e[0] = -e[0], e[1] = -e[1];
  ex = e[0];
  ey = e[1];
}

/// A sphere map's straight colour and alpha at eye-space normal (ex, ey): bilinear with exact
/// weights in the square RGBA map of `size`² texels, the position clamped inside the disc.
template <typename Real>
LWV_HOST_DEVICE LWV_MARCH_INLINE void sphereMapAt(const float* rgba, int size, Real ex, Real ey, Real* out) {
  const Real n = static_cast<Real>(size);
  const Real r = hd::squareRoot(ex * ex + ey * ey), limit = 1 - Real(1.5) / n;
  if (r > limit) ex *= limit / r, ey *= limit / r;
  const Real fx = (ex + 1) * Real(0.5) * n - Real(0.5), fy = (1 - ey) * Real(0.5) * n - Real(0.5);
  const std::int64_t ix = hd::clampTo<std::int64_t>(static_cast<std::int64_t>(fx), 0, size - 2);
  const std::int64_t iy = hd::clampTo<std::int64_t>(static_cast<std::int64_t>(fy), 0, size - 2);
  const Real tx = hd::clampTo<Real>(fx - static_cast<Real>(ix), 0, 1), ty = hd::clampTo<Real>(fy - static_cast<Real>(iy), 0, 1);
  for (int k = 0; k < 4; ++k) {
    const auto at = [&](std::int64_t x, std::int64_t y) { return static_cast<Real>(rgba[(y * size + x) * 4 + k]); };
    const Real top = at(ix, iy) + tx * (at(ix + 1, iy) - at(ix, iy));
    const Real bottom = at(ix, iy + 1) + tx * (at(ix + 1, iy + 1) - at(ix, iy + 1));
    out[k] = top + ty * (bottom - top);
  }
  if (out[3] > 0) out[0] /= out[3], out[1] /= out[3], out[2] /= out[3];
}

/// A lit-sphere style on colour c: the map's colour times the row's brightness, its alpha
/// scaling the opacity.
template <typename Real, typename Axis>
LWV_HOST_DEVICE LWV_MARCH_INLINE void litSphereShade(const Real* n, Real length, const Axis& right, const Axis& up, const Axis& forward,
                                           const float* map, int size, Rgba4<Real>& c) {
  Real ex, ey, m[4];
  eyeSpaceNormal(n, length, right, up, forward, ex, ey);
  sphereMapAt(map, size, ex, ey, m);
  c.r = hd::minOf<Real>(1, m[0] * c.brightness);
  c.g = hd::minOf<Real>(1, m[1] * c.brightness);
  c.b = hd::minOf<Real>(1, m[2] * c.brightness);
  c.a = c.a * m[3];
}

}  // namespace lwv::rendering
