#include "editing/slice_stroke.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/common/input_error.hpp"
#include "editing/inference/feature_inference.hpp"

namespace lwv::kernel {

void checkSlicePoints(const lwv::Dims& dims, const SlicePlane& plane, const std::vector<lwv::PixelPoint>& points,
                      const std::string& where) {
  if (plane.axis < 0 || plane.axis > 2) throw InputError(where, "the slice's 'axis' must be x, y or z");
  const auto n = static_cast<std::int64_t>(dims[static_cast<std::size_t>(plane.axis)]);
  if (plane.index < 0 || plane.index >= n)
    throw InputError(where, "slice " + std::to_string(plane.index) + " is outside the grid (0 to " + std::to_string(n - 1) + " along " +
                                std::string(1, static_cast<char>('x' + plane.axis)) + ")");
  const auto [u, v] = planeAxes(plane.axis);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (!(p.x >= 0 && p.x <= dims[static_cast<std::size_t>(u)] - 1.0 && p.y >= 0 && p.y <= dims[static_cast<std::size_t>(v)] - 1.0))
      throw InputError(where, "point " + std::to_string(i) + " is outside the slice (" + std::to_string(dims[static_cast<std::size_t>(u)]) +
                                  "x" + std::to_string(dims[static_cast<std::size_t>(v)]) + " voxels)");
  }
}

namespace {

double distanceToSegment(double x, double y, const lwv::PixelPoint& a, const lwv::PixelPoint& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

}  // namespace

std::vector<std::uint64_t> sliceFootprint(const lwv::Dims& dims, const SlicePlane& plane, const std::vector<lwv::PixelPoint>& points,
                                          double radius) {
  std::vector<std::uint64_t> out;
  if (points.empty() || plane.axis < 0 || plane.axis > 2) return out;
  const auto [u, v] = planeAxes(plane.axis);
  const auto nu = static_cast<long>(dims[static_cast<std::size_t>(u)]), nv = static_cast<long>(dims[static_cast<std::size_t>(v)]);
  double loU = points[0].x, hiU = loU, loV = points[0].y, hiV = loV;
  for (const auto& p : points) loU = std::min(loU, p.x), hiU = std::max(hiU, p.x), loV = std::min(loV, p.y), hiV = std::max(hiV, p.y);
  const long u0 = std::max(0L, static_cast<long>(std::floor(loU - radius))), u1 = std::min(nu - 1, static_cast<long>(std::ceil(hiU + radius)));
  const long v0 = std::max(0L, static_cast<long>(std::floor(loV - radius))), v1 = std::min(nv - 1, static_cast<long>(std::ceil(hiV + radius)));
  for (long b = v0; b <= v1; ++b)
    for (long a = u0; a <= u1; ++a) {
      double d = std::hypot(a - points[0].x, b - points[0].y);
      for (std::size_t i = 1; i < points.size() && d > radius; ++i)
        d = std::min(d, distanceToSegment(static_cast<double>(a), static_cast<double>(b), points[i - 1], points[i]));
      if (d > radius) continue;
      std::array<std::size_t, 3> c{};
      c[static_cast<std::size_t>(plane.axis)] = static_cast<std::size_t>(plane.index);
      c[static_cast<std::size_t>(u)] = static_cast<std::size_t>(a), c[static_cast<std::size_t>(v)] = static_cast<std::size_t>(b);
      out.push_back(lwv::voxelIndex(dims, c[0], c[1], c[2]));
    }
  std::sort(out.begin(), out.end());
  return out;
}

lwv::Inference inferFromVoxels(const lwv::VolumeView& volume, const lwv::LabelView& labels, const std::vector<std::uint64_t>& voxels,
                               const std::set<lwv::BranchId>& locks, const std::vector<std::set<lwv::BranchId>>& groups,
                               lwv::Scope scope, std::size_t branchCount) {
  lwv::Inference result;
  std::map<lwv::BranchId, std::vector<std::pair<float, float>>> own;  // per covered branch: (value, weight)
  std::vector<std::pair<float, float>> all;
  for (std::uint64_t i : voxels) {
    if (i >= labels.size()) continue;
    const lwv::BranchId b = labels.data[i];
    if (b >= branchCount || locks.count(b)) continue;
    const auto s = static_cast<float>(volume.normalizedAt(i));
    own[b].emplace_back(s, 1.f);
    all.emplace_back(s, 1.f);
  }
  if (own.empty()) return result;
  std::size_t most = 0;
  for (const auto& [b, samples] : own)
    if (samples.size() > most) most = samples.size(), result.workingBranch = b;
  std::set<lwv::BranchId> set;
  if (scope == lwv::Scope::Global) {
    for (std::size_t b = 0; b < branchCount; ++b) set.insert(static_cast<lwv::BranchId>(b));
  } else {
    for (const auto& [b, samples] : own) {
      set.insert(b);
      if (scope == lwv::Scope::Group)
        for (const auto& g : groups)
          if (g.count(b)) set.insert(g.begin(), g.end());
    }
  }
  const auto shared = clusterValues(all);
  for (lwv::BranchId b : set) {
    if (locks.count(b) || b >= branchCount) continue;
    result.branches.push_back(b);
    const auto it = own.find(b);
    result.ranges.push_back(it == own.end() ? shared : clusterValues(it->second));
  }
  return result;
}

SliceStrokeContext::SliceStrokeContext(EditDocument& document, RendererSession& renderer, SlicePlane plane, double radius)
    : StrokeContext(document, renderer.branches(), renderer, lwv::Image{}), edits_(document), scene_(renderer), plane_(plane),
      radius_(radius) {}

lwv::Inference SliceStrokeContext::infer(const lwv::Stroke& stroke, lwv::Scope scope) {
  std::vector<lwv::PixelPoint> points;
  for (const auto& p : stroke.points)
    if (std::isfinite(p.x) && std::isfinite(p.y)) points.push_back({p.x, p.y});
  const lwv::Dims& dims = scene_.bundle().volume.dims;
  return inferFromVoxels(scene_.bundle().volume.view(), scene_.labels(), sliceFootprint(dims, plane_, points, radius_), edits_.sets().locks,
                         edits_.sets().groups, scope, edits_.table().rows());
}

}  // namespace lwv::kernel
