// lwv SDK — the one camera every renderer uses, and the primary rays it defines.
//
// World space: voxel (i, j, k) sits at (i·sx, j·sy, k·sz); the volume's box spans from the first
// to the last voxel centre. The camera orbits a target:
//  * azimuth 0, elevation 0 looks along −z at the x–y plane with +y up;
//  * azimuth (degrees) turns the eye about +y (positive: the eye moves toward +x);
//  * elevation (degrees) turns it about the camera's right axis (positive: the eye moves up);
//  * roll (degrees, ABI 1.3) then turns the image's right and up axes about the view direction
//    (positive: up turns towards the unrolled right axis). 0 keeps +y up at elevation 0; the view
//    presets of a patient orientation need it (a lateral view of an axial CT has superior up).
// Images: origin at the top-left pixel, pixel centres at +0.5.
// All functions here are pure and header-only so that every renderer, and the kernel's feature
// inference, computes bit-identical rays from the same numbers.
#pragma once

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <lwv/host_device.hpp>
#include <lwv/volume.hpp>

namespace lwv {

using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? (1.0 / n) * a : Vec3{0.0, 0.0, 0.0};
}

/// An orbit camera. Distances are world units, angles degrees.
struct Camera {
  Vec3 target{0.0, 0.0, 0.0};
  double distance = 1.0;       ///< eye to target, > 0
  double azimuth = 0.0;
  double elevation = 0.0;
  bool orthographic = false;
  double fovY = 30.0;          ///< perspective: full vertical field of view, (0, 180)
  double orthoHalfHeight = 1.0;  ///< orthographic: half the view's height in world units, > 0
  double roll = 0.0;           ///< degrees about the view direction (ABI 1.3; appended, so 1.2 plugins read the rest)
  friend bool operator==(const Camera&, const Camera&) = default;
};

/// Output image size in pixels.
struct Viewport {
  std::uint32_t width = 800;
  std::uint32_t height = 600;
  friend bool operator==(const Viewport&, const Viewport&) = default;
};

/// Eye position and orthonormal axes of a camera.
struct CameraBasis {
  Vec3 eye, forward, right, up;
};

inline constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

inline CameraBasis basisOf(const Camera& c) {
  const double az = c.azimuth * kDegToRad, el = c.elevation * kDegToRad;
  const Vec3 toEye{std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)};
  CameraBasis b;
  b.eye = c.target + c.distance * toEye;
  b.forward = -1.0 * toEye;
  const Vec3 right{std::cos(az), 0.0, -std::sin(az)};  // independent of elevation: never degenerate
  const Vec3 up = cross(right, b.forward);
  if (c.roll == 0.0) {
    b.right = right;
    b.up = up;
  } else {  // rotated about the forward axis
    const double r = c.roll * kDegToRad, cr = std::cos(r), sr = std::sin(r);
    b.right = cr * right - sr * up;
    b.up = cr * up + sr * right;
  }
  return b;
}

/// World-space extent of the volume's box (first to last voxel centre).
inline Vec3 boxExtent(const Dims& dims, const std::array<double, 3>& spacing) {
  return {(dims[0] - 1.0) * spacing[0], (dims[1] - 1.0) * spacing[1], (dims[2] - 1.0) * spacing[2]};
}

/// The camera that frames the whole box at zoom 1 (its bounding sphere fits the view's height);
/// zoom > 1 moves closer. A degenerate box (a single voxel) is framed as a unit sphere.
inline Camera framingCamera(const Dims& dims, const std::array<double, 3>& spacing, double azimuth,
                            double elevation, double zoom, bool orthographic, double fovY = 30.0) {
  const Vec3 extent = boxExtent(dims, spacing);
  double radius = 0.5 * std::sqrt(dot(extent, extent));
  if (!(radius > 0.0)) radius = 1.0;
  if (!(zoom > 0.0)) zoom = 1.0;
  Camera c;
  c.target = 0.5 * extent;
  c.azimuth = azimuth;
  c.elevation = elevation;
  c.orthographic = orthographic;
  c.fovY = fovY;
  c.distance = radius / std::sin(0.5 * fovY * kDegToRad) / zoom;
  c.orthoHalfHeight = radius / zoom;
  if (orthographic) c.distance = std::max(c.distance, 2.0 * radius);  // eye outside the box
  return c;
}

struct Ray {
  Vec3 origin;
  Vec3 direction;  ///< unit length
};

/// The primary ray's formula on plain numbers: the ray through pixel (px, py) of a width × height
/// image (pixel centres at +0.5, origin top-left), for a camera at `eye` with unit axes forward,
/// right and up and half extents halfX, halfY of its image plane (at distance 1; orthographic:
/// in world units). Host and device: the CPU renderer (through RayGenerator) and a CUDA
/// renderer's kernels call this one function.
LWV_HOST_DEVICE inline void rayThroughPixel(const double* eye, const double* forward, const double* right, const double* up,
                                            double halfX, double halfY, bool orthographic, double width, double height,
                                            double px, double py, double* origin, double* direction) {
  const double ndcX = 2.0 * px / width - 1.0;
  const double ndcY = 1.0 - 2.0 * py / height;
  const double sx = ndcX * halfX, sy = ndcY * halfY;
  if (orthographic) {
    for (int a = 0; a < 3; ++a) {
      origin[a] = eye[a] + sx * right[a] + sy * up[a];
      direction[a] = forward[a];
    }
    return;
  }
  double d[3], squared = 0;
  for (int a = 0; a < 3; ++a) {
    origin[a] = eye[a];
    d[a] = forward[a] + sx * right[a] + sy * up[a];
  }
  for (int a = 0; a < 3; ++a) squared += d[a] * d[a];
#if defined(__CUDA_ARCH__)
  const double n = sqrt(squared);
#else
  const double n = std::sqrt(squared);
#endif
  const double inverse = n > 0.0 ? 1.0 / n : 0.0;
  for (int a = 0; a < 3; ++a) direction[a] = n > 0.0 ? inverse * d[a] : 0.0;
}

/// Primary rays of one camera and viewport, with the camera's basis computed once.
class RayGenerator {
 public:
  RayGenerator(const Camera& c, const Viewport& vp)
      : b_(basisOf(c)), ortho_(c.orthographic), width_(vp.width), height_(vp.height) {
    const double aspect = static_cast<double>(vp.width) / static_cast<double>(vp.height);
    halfY_ = c.orthographic ? c.orthoHalfHeight : std::tan(0.5 * c.fovY * kDegToRad);
    halfX_ = halfY_ * aspect;
  }
  /// The ray through pixel coordinates (px, py) — pixel centres at +0.5, origin top-left.
  Ray operator()(double px, double py) const {
    Ray ray;
    rayThroughPixel(b_.eye.data(), b_.forward.data(), b_.right.data(), b_.up.data(), halfX_, halfY_, ortho_, width_, height_, px,
                    py, ray.origin.data(), ray.direction.data());
    return ray;
  }

 private:
  CameraBasis b_;
  bool ortho_;
  double width_, height_, halfX_ = 1, halfY_ = 1;
};

/// Where a world-space point appears in the image (pixel coordinates, origin top-left), or false
/// when it lies behind a perspective camera. The inverse of primaryRay for points on the ray.
inline bool projectToPixel(const Camera& c, const Viewport& vp, const Vec3& world, double& px, double& py) {
  const CameraBasis b = basisOf(c);
  const Vec3 d = world - b.eye;
  const double aspect = static_cast<double>(vp.width) / static_cast<double>(vp.height);
  double ndcX, ndcY;
  if (c.orthographic) {
    ndcX = dot(d, b.right) / (c.orthoHalfHeight * aspect);
    ndcY = dot(d, b.up) / c.orthoHalfHeight;
  } else {
    const double depth = dot(d, b.forward);
    if (!(depth > 0)) return false;
    const double t = std::tan(0.5 * c.fovY * kDegToRad);
    ndcX = dot(d, b.right) / (depth * t * aspect);
    ndcY = dot(d, b.up) / (depth * t);
  }
  px = (ndcX + 1.0) * 0.5 * vp.width;
  py = (1.0 - ndcY) * 0.5 * vp.height;
  return true;
}

/// The primary ray through pixel coordinates (px, py) — pixel centres at +0.5, origin top-left.
inline Ray primaryRay(const Camera& c, const Viewport& vp, double px, double py) { return RayGenerator(c, vp)(px, py); }

}  // namespace lwv
