// Synthetic volumes with known features, the properties of real data that broke the regions:
// a saturated tube tree with a saturated ball on one tube (an angiography's vessels and aneurism,
// all at the top of the range), nested shells, and two blobs touching at a neck. Noise over the
// background, partial volume at every border, specks of noise. Each scene returns its volume and
// the masks of its features, so that tests count voxels against what is known to be there.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/volume/volume.hpp"

namespace lwv::test {

struct FeatureScene {
  kernel::Volume volume;
  std::vector<std::uint8_t> feature;  ///< per voxel: 0 none, else the feature's number (scene's own)
};

namespace detail {

using Point = std::array<double, 3>;

inline double distanceToSegment(const Point& p, const Point& a, const Point& b) {
  Point ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  const double t = std::clamp((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / len2, 0.0, 1.0);
  const Point q{a[0] + t * ab[0] - p[0], a[1] + t * ab[1] - p[1], a[2] + t * ab[2] - p[2]};
  return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
}

inline double distance(const Point& a, const Point& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Partial volume: the share of a voxel inside a surface at signed distance `inside` (> 0 inside).
inline double coverage(double inside) { return std::clamp(inside + 0.5, 0.0, 1.0); }

// Calls f(point, index) for every voxel, x fastest.
template <typename F>
void forEachVoxel(const lwv::Dims& dims, F&& f) {
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) f(Point{double(x), double(y), double(z)}, lwv::voxelIndex(dims, x, y, z));
}

}  // namespace detail

/// A tube tree (radius `tubeRadius`) and a ball (radius `ballRadius`) bulging from one tube,
/// both of a true density far above the range's top, so that both are saturated at 255 in
/// uint8; background noise around 20 (σ 6) and `specks` single-voxel specks of 200–250.
/// Features: 1 the ball's voxels at 255 outside the tubes, 2 the tube tree's voxels (outside
/// the ball). The ball faces the default camera (+z).
inline FeatureScene saturatedTubeTreeWithBall(std::uint32_t seed = 1, lwv::Dims dims = {72, 72, 48},
                                              double tubeRadius = 2.5, double ballRadius = 7.0, int specks = 40) {
  using detail::Point;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  const double cx = dims[0] / 2.0, cz = dims[2] / 2.0 - 4.0;
  // A trunk along y and three branches, all in the slab around z = cz.
  const std::vector<std::pair<Point, Point>> tubes{
      {{cx, 4, cz}, {cx, dims[1] - 5.0, cz}},
      {{cx, dims[1] * 0.35, cz}, {dims[0] - 6.0, dims[1] * 0.15, cz}},
      {{cx, dims[1] * 0.6, cz}, {6, dims[1] * 0.8, cz}},
      {{cx, dims[1] * 0.75, cz}, {dims[0] - 8.0, dims[1] - 6.0, cz + 3}},
  };
  // The ball sits on the trunk, towards the camera, overlapping the tube by a third of its radius.
  const Point ball{cx, dims[1] * 0.5, cz + tubeRadius + ballRadius * 0.7};
  FeatureScene s;
  std::vector<double> values(lwv::voxelCount(dims));
  s.feature.assign(values.size(), 0);
  detail::forEachVoxel(dims, [&](const Point& p, std::size_t i) {
    double tube = 1e9;
    for (const auto& [a, b] : tubes) tube = std::min(tube, detail::distanceToSegment(p, a, b));
    const double inBall = ballRadius - detail::distance(p, ball), inTube = tubeRadius - tube;
    const double share = std::max(detail::coverage(inBall), detail::coverage(inTube));
    const double f = 20.0 + noise(rng) + share * 1000.0;  // far above 255: saturated
    values[i] = std::clamp(std::round(f), 0.0, 255.0);
    if (inTube >= 0.0) s.feature[i] = 2;
    else if (inBall >= 0.0 && values[i] == 255.0) s.feature[i] = 1;
  });
  std::uniform_int_distribution<std::uint32_t> at(2, dims[0] - 3);
  for (int k = 0; k < specks; ++k) {
    const std::uint32_t x = at(rng), y = at(rng) % (dims[1] - 4) + 2, z = at(rng) % (dims[2] - 4) + 2;
    const std::size_t i = lwv::voxelIndex(dims, x, y, z);
    if (s.feature[i] == 0 && values[i] < 100) values[i] = 200.0 + rng() % 50;
  }
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::UInt8, values);
  return s;
}

/// Two saturated balls (radius `radius`) touching through a neck (a tube of radius `neck`),
/// background noise as above. Features 1 and 2: the balls' saturated voxels outside the neck.
inline FeatureScene blobsTouchingAtANeck(std::uint32_t seed = 2, lwv::Dims dims = {64, 36, 36}, double radius = 8.0,
                                         double neck = 3.0) {
  using detail::Point;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  const Point a{dims[0] * 0.3, dims[1] / 2.0, dims[2] / 2.0}, b{dims[0] * 0.7, dims[1] / 2.0, dims[2] / 2.0};
  FeatureScene s;
  std::vector<double> values(lwv::voxelCount(dims));
  s.feature.assign(values.size(), 0);
  detail::forEachVoxel(dims, [&](const Point& p, std::size_t i) {
    const double inA = radius - detail::distance(p, a), inB = radius - detail::distance(p, b);
    const double inNeck = neck - detail::distanceToSegment(p, a, b);
    const double share = std::max({detail::coverage(inA), detail::coverage(inB), detail::coverage(inNeck)});
    values[i] = std::clamp(std::round(20.0 + noise(rng) + share * 1000.0), 0.0, 255.0);
    if (values[i] == 255.0 && inNeck < 0.0) s.feature[i] = inA >= 0.0 ? 1 : inB >= 0.0 ? 2 : 0;
  });
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::UInt8, values);
  return s;
}

/// One straight saturated tube along x (radius `radius`, from x = 4 to x = dims[0] − 5, through
/// the centre of the y–z section), background noise as above: a single branch that only a split can
/// cut. Feature 1: the tube's voxels (centres inside its surface).
inline FeatureScene saturatedTube(std::uint32_t seed = 4, lwv::Dims dims = {64, 32, 32}, double radius = 4.0) {
  using detail::Point;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 6.0);
  const Point a{4, (dims[1] - 1) / 2.0, (dims[2] - 1) / 2.0}, b{dims[0] - 5.0, (dims[1] - 1) / 2.0, (dims[2] - 1) / 2.0};
  FeatureScene s;
  std::vector<double> values(lwv::voxelCount(dims));
  s.feature.assign(values.size(), 0);
  detail::forEachVoxel(dims, [&](const Point& p, std::size_t i) {
    const double inTube = radius - detail::distanceToSegment(p, a, b);
    values[i] = std::clamp(std::round(20.0 + noise(rng) + detail::coverage(inTube) * 1000.0), 0.0, 255.0);
    if (inTube >= 0.0) s.feature[i] = 1;
  });
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::UInt8, values);
  return s;
}

/// Nested shells of distinct densities (segmented data: few levels, every shell a plateau):
/// a core of radius r/3 at 240, a shell to 2r/3 at 160, an outer shell to r at 80, background 0
/// with a little noise. Features 1, 2, 3: core, middle shell, outer shell.
inline FeatureScene nestedShells(std::uint32_t seed = 3, lwv::Dims dims = {40, 40, 40}, double r = 17.0) {
  std::mt19937 rng(seed);
  const double c = (dims[0] - 1) / 2.0;
  FeatureScene s;
  std::vector<double> values(lwv::voxelCount(dims));
  s.feature.assign(values.size(), 0);
  detail::forEachVoxel(dims, [&](const detail::Point& p, std::size_t i) {
    const double d = detail::distance(p, {c, c, c});
    const int shell = d < r / 3 ? 1 : d < 2 * r / 3 ? 2 : d < r ? 3 : 0;
    const double base[] = {0.0, 240.0, 160.0, 80.0};
    values[i] = base[shell] + (shell == 0 ? static_cast<double>(rng() % 3) : 0.0);
    s.feature[i] = static_cast<std::uint8_t>(shell);
  });
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::UInt8, values);
  return s;
}

/// Nested shells of `levels` materials (the background included): the background at 0 with a
/// little noise, then shells of equal thickness out to radius r, their values rising evenly inwards
/// to 240 (the core). Feature k (1 … levels − 1): the k-th shell from the outside.
inline FeatureScene nestedShellsOf(int levels, std::uint32_t seed = 3, lwv::Dims dims = {48, 48, 48}, double r = 22.0) {
  std::mt19937 rng(seed);
  const double c = (dims[0] - 1) / 2.0;
  const int shells = levels - 1;
  FeatureScene s;
  std::vector<double> values(lwv::voxelCount(dims));
  s.feature.assign(values.size(), 0);
  detail::forEachVoxel(dims, [&](const detail::Point& p, std::size_t i) {
    const double d = detail::distance(p, {c, c, c});
    const int shell = d >= r ? 0 : 1 + std::min(shells - 1, static_cast<int>((r - d) / (r / shells)));
    values[i] = shell == 0 ? static_cast<double>(rng() % 3) : 240.0 * shell / shells;
    s.feature[i] = static_cast<std::uint8_t>(shell);
  });
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::UInt8, values);
  return s;
}

}  // namespace lwv::test
