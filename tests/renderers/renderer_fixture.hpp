// Builds analytic scenes and renders them through a renderer plugin loaded by the kernel's host.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "render/plugins/plugin_host.hpp"
#include "core/volume/volume.hpp"

namespace lwv::test {

struct SceneData {
  kernel::Volume volume;
  std::vector<lwv::BranchId> labels;
  lwv::BranchList branches;
  std::vector<std::uint8_t> property;  ///< the 2-D transfer functions' second property, or empty
  lwv::Scene scene() const {
    lwv::Scene s;
    s.volume = volume.view();
    if (!labels.empty()) s.labels = {volume.dims, labels.data()};
    s.branches = &branches;
    if (!property.empty()) s.property = property.data();
    return s;
  }
};

inline SceneData makeScene(lwv::Dims dims, const std::function<double(double, double, double)>& f,
                           std::array<double, 3> spacing = {1, 1, 1},
                           const std::function<lwv::BranchId(double, double, double)>& label = nullptr) {
  std::vector<double> values(lwv::voxelCount(dims));
  SceneData s;
  if (label) s.labels.resize(values.size());
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) {
        values[lwv::voxelIndex(dims, x, y, z)] = f(x, y, z);
        if (label) s.labels[lwv::voxelIndex(dims, x, y, z)] = label(x, y, z);
      }
  s.volume = kernel::makeVolume(dims, lwv::ScalarType::Float32, values, spacing);
  lwv::BranchId rows = 1;
  for (auto l : s.labels) rows = std::max<lwv::BranchId>(rows, static_cast<lwv::BranchId>(l + 1));
  s.branches.resize(rows);
  for (lwv::BranchId b = 0; b < rows; ++b) s.branches[b].id = b;
  return s;
}

/// Three blobs of the same density along x (branches 1, 2, 3), with a second property of 50, 150
/// and 250 over the thirds of the box: only a 2-D transfer function tells the blobs apart by it.
inline SceneData threeBlobsWithProperty() {
  const auto blob = [](double x, double y, double z) {
    double f = 0;
    for (double cx : {6.0, 16.0, 26.0}) f = std::max(f, std::exp(-((x - cx) * (x - cx) + (y - 6) * (y - 6) + (z - 6) * (z - 6)) / 6.0));
    return f;
  };
  const auto third = [](double x) { return x < 11 ? 0 : (x < 21 ? 1 : 2); };
  SceneData s = makeScene({33, 13, 13}, blob, {1, 1, 1}, [&](double x, double, double) { return static_cast<lwv::BranchId>(1 + third(x)); });
  s.property.resize(s.volume.size());
  for (std::uint32_t z = 0; z < 13; ++z)
    for (std::uint32_t y = 0; y < 13; ++y)
      for (std::uint32_t x = 0; x < 33; ++x) s.property[lwv::voxelIndex(s.volume.dims, x, y, z)] = static_cast<std::uint8_t>(50 + 100 * third(x));
  return s;
}

/// A table whose every row is the constant (r, g, b, a).
/// A split's scenes (ABI 1.2 Renderer::updateLabels): a ramp along x in four branches of 4 voxels'
/// width, then the same volume with a slab (x 9..13) moved to a new, fifth branch. Only branch 4
/// is visible in the table: every brick the slab touches was empty before the split.
struct SplitScenes {
  SceneData before, after;
  lwv::TransferFunctionTable table;
};
inline SplitScenes splitScenes() {
  SplitScenes s;
  const auto ramp = [](double x, double y, double z) { return 0.2 + 0.02 * x + 0.01 * y + 0.005 * z; };
  s.before = makeScene({24, 20, 18}, ramp, {1, 1, 1}, [](double x, double, double) { return static_cast<lwv::BranchId>(x / 6); });
  s.after = makeScene({24, 20, 18}, ramp, {1, 1, 1}, [](double x, double y, double) {
    return static_cast<lwv::BranchId>(x >= 9 && x <= 13 && y >= 4 ? 4 : x / 6);
  });
  s.table = lwv::TransferFunctionTable(5, 256);
  for (std::size_t i = 0; i < s.table.bins(); ++i) s.table.at(4, i) = {0.9f, 0.3f, 0.1f, 0.3f};
  return s;
}

inline lwv::TransferFunctionTable constantTable(std::size_t rows, lwv::Rgba c) {
  lwv::TransferFunctionTable t(rows, 256);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t b = 0; b < t.bins(); ++b) t.at(r, b) = c;
  return t;
}

/// Orthographic camera looking along −z, framing the box.
inline lwv::Camera orthoFront(const kernel::Volume& v, double zoom = 1.0) {
  return lwv::framingCamera(v.dims, v.spacing, 0, 0, zoom, true);
}

/// Orthographic camera along −z whose view spans exactly the box's x extent across the image width.
inline lwv::Camera orthoFitWidth(const kernel::Volume& v, const lwv::Viewport& vp) {
  lwv::Camera c = orthoFront(v);
  const double halfWidth = 0.5 * (v.dims[0] - 1) * v.spacing[0];
  c.orthoHalfHeight = halfWidth * vp.height / vp.width;
  return c;
}

/// The image column whose pixel centre sees index-space x under orthoFitWidth.
inline std::uint32_t columnOf(const kernel::Volume& v, const lwv::Viewport& vp, double x) {
  const double fraction = x / (v.dims[0] - 1.0);
  return std::min(vp.width - 1, static_cast<std::uint32_t>(fraction * vp.width));
}

inline double maxAbsDifference(const lwv::Image& a, const lwv::Image& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) m = std::max(m, std::abs(double{a.rgba[i]} - b.rgba[i]));
  return m;
}

/// A square image turned a quarter turn counter-clockwise: what a camera with roll +90° shows
/// of the view the unrolled camera gave as `unrolled` (its right axis is the unrolled down, its up
/// the unrolled right, so pixel (i, j) sees what (n−1−j, i) saw).
inline lwv::Image quarterTurn(const lwv::Image& unrolled) {
  const std::uint32_t n = unrolled.width;
  lwv::Image turned(n, n);
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i)
      for (int c = 0; c < 4; ++c) turned.pixel(i, j)[c] = unrolled.pixel(n - 1 - j, i)[c];
  return turned;
}

/// An asymmetric scene (a blob off the centre in every axis on a ramp) and a view of it at an
/// angle: a rolled image that came out unrolled, mirrored or turned the wrong way differs.
inline SceneData lopsidedBlob() {
  return makeScene({21, 19, 17}, [](double x, double y, double z) {
    return 0.3 * x / 20 + std::exp(-((x - 5) * (x - 5) + (y - 13) * (y - 13) + (z - 6) * (z - 6)) / 8.0);
  });
}

inline bool allFinite(const lwv::Image& image) {
  for (float c : image.rgba)
    if (!std::isfinite(c) || c < 0.f || c > 1.f) return false;
  return true;
}

}  // namespace lwv::test
