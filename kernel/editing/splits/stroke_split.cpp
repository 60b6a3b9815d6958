#include "editing/splits/stroke_split.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include <lwv/camera.hpp>

#include "core/common/input_error.hpp"
#include "editing/stroke_context.hpp"
#include "editing/splits/branch_cut.hpp"

namespace lwv::kernel {

namespace {

/// The stroke as a polyline in the image, its segments bucketed in square cells so that the
/// segment nearest a point is found by looking at a few cells.
class StrokeLine {
 public:
  explicit StrokeLine(std::vector<lwv::PixelPoint> points) : points_(std::move(points)) {
    for (std::size_t s = 0; s + 1 < points_.size(); ++s) {
      const auto& a = points_[s];
      const auto& b = points_[s + 1];
      for (auto cx = cellOf(std::min(a.x, b.x)); cx <= cellOf(std::max(a.x, b.x)); ++cx)
        for (auto cy = cellOf(std::min(a.y, b.y)); cy <= cellOf(std::max(a.y, b.y)); ++cy) cells_[key(cx, cy)].push_back(s);
    }
  }

  struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    int side = 1;  ///< +1 left of the stroke's direction in the image, −1 right
  };

  /// The nearest segment among those within about `radius` pixels (all of them when none is).
  /// Near a perspective camera's eye a voxel spans thousands of pixels: where the cells to look at
  /// outnumber the segments, the segments are looked at instead.
  Nearest nearest(double x, double y, double radius) const {
    Nearest best;
    const double cells = std::ceil(std::min(radius, 1e7) / kCell);
    const std::size_t segments = points_.size() > 1 ? points_.size() - 1 : 0;
    if ((2 * cells + 1) * (2 * cells + 1) > static_cast<double>(segments) || !(std::abs(x) < 1e9 && std::abs(y) < 1e9)) {
      for (std::size_t s = 0; s < segments; ++s) consider(s, x, y, best);
      return best;
    }
    const auto r = static_cast<std::int64_t>(cells);
    const std::int64_t cx = cellOf(x), cy = cellOf(y);
    for (std::int64_t i = cx - r; i <= cx + r; ++i)
      for (std::int64_t j = cy - r; j <= cy + r; ++j)
        if (const auto it = cells_.find(key(i, j)); it != cells_.end())
          for (std::size_t s : it->second) consider(s, x, y, best);
    if (std::isinf(best.distance))
      for (std::size_t s = 0; s < segments; ++s) consider(s, x, y, best);
    return best;
  }

 private:
  static constexpr double kCell = 4.0;  // pixels
  static std::int64_t cellOf(double v) { return static_cast<std::int64_t>(std::floor(v / kCell)); }
  static std::int64_t key(std::int64_t cx, std::int64_t cy) { return (cx + (1 << 20)) * (std::int64_t{1} << 22) + (cy + (1 << 20)); }

  void consider(std::size_t s, double x, double y, Nearest& best) const {
    const auto& a = points_[s];
    const auto& b = points_[s + 1];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = x - (a.x + t * dx), ey = y - (a.y + t * dy);
    const double d = std::sqrt(ex * ex + ey * ey);
    if (d >= best.distance) return;
    best.distance = d;
    best.side = dx * (y - a.y) - dy * (x - a.x) >= 0 ? 1 : -1;
  }

  std::vector<lwv::PixelPoint> points_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

/// Where a voxel centre appears in the image, and how many world units one pixel spans at its
/// depth (lwv::projectToPixel's arithmetic, with the basis computed once).
class VoxelProjector {
 public:
  VoxelProjector(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::Dims& dims, const std::array<double, 3>& spacing)
      : basis_(lwv::basisOf(camera)), camera_(camera), width_(viewport.width), height_(viewport.height), dims_(dims), spacing_(spacing) {
    aspect_ = width_ / height_;
    tanHalf_ = std::tan(0.5 * camera.fovY * lwv::kDegToRad);
  }

  struct Projection {
    double x = 0, y = 0, pixelWorld = 0;  ///< pixel coordinates; world units per pixel there
    bool visible = false;                 ///< false behind a perspective camera
  };

  Projection operator()(std::uint64_t voxel) const {
    const double ix = static_cast<double>(voxel % dims_[0]), iy = static_cast<double>((voxel / dims_[0]) % dims_[1]),
                 iz = static_cast<double>(voxel / (std::uint64_t{dims_[0]} * dims_[1]));
    const lwv::Vec3 d = lwv::Vec3{ix * spacing_[0], iy * spacing_[1], iz * spacing_[2]} - basis_.eye;
    Projection p;
    double ndcX, ndcY;
    if (camera_.orthographic) {
      ndcX = lwv::dot(d, basis_.right) / (camera_.orthoHalfHeight * aspect_);
      ndcY = lwv::dot(d, basis_.up) / camera_.orthoHalfHeight;
      p.pixelWorld = 2.0 * camera_.orthoHalfHeight / height_;
    } else {
      const double depth = lwv::dot(d, basis_.forward);
      if (!(depth > 0)) return p;
      ndcX = lwv::dot(d, basis_.right) / (depth * tanHalf_ * aspect_);
      ndcY = lwv::dot(d, basis_.up) / (depth * tanHalf_);
      p.pixelWorld = 2.0 * depth * tanHalf_ / height_;
    }
    p.x = (ndcX + 1.0) * 0.5 * width_;
    p.y = (1.0 - ndcY) * 0.5 * height_;
    p.visible = p.pixelWorld > 0;
    return p;
  }

 private:
  lwv::CameraBasis basis_;
  lwv::Camera camera_;
  double width_, height_, aspect_ = 1, tanHalf_ = 1;
  lwv::Dims dims_;
  std::array<double, 3> spacing_;
};

/// The branch the stroke's rays see most, and where they see it: one voxel per ray.
struct StrokeHits {
  lwv::BranchId branch = 0;
  std::vector<std::uint64_t> voxels;
};

StrokeHits hitsUnder(const std::vector<lwv::RayTrace>& traces, const lwv::LabelView& labels, const std::string& where) {
  // (hits outside the visible region are dropped by the caller)
  std::map<lwv::BranchId, double> seen;
  for (const auto& t : traces)
    for (const auto& s : t.samples) seen[s.branch] += s.visibility;
  const auto most = std::max_element(seen.begin(), seen.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  if (most == seen.end() || !(most->second > 0)) throw InputError(where, "nothing visible under the stroke to split");
  StrokeHits hits{most->first, {}};
  const lwv::Dims& d = labels.dims;
  for (const auto& t : traces) {
    const lwv::RaySample* best = nullptr;
    for (const auto& s : t.samples)
      if (s.branch == hits.branch && s.visibility > 0 && (!best || s.visibility > best->visibility)) best = &s;
    if (!best) continue;
    std::array<std::uint64_t, 3> c{};
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<std::uint64_t>(std::clamp(std::lround(best->position[k]), 0L, static_cast<long>(d[k]) - 1));
    const std::uint64_t v = c[0] + std::uint64_t{d[0]} * (c[1] + std::uint64_t{d[1]} * c[2]);
    if (labels.data[v] == hits.branch) hits.voxels.push_back(v);
  }
  return hits;
}

/// The bins of a branch's row that are not transparent, or beside one that is not.
std::vector<bool> visibleBins(const lwv::TransferFunctionTable& table, lwv::BranchId branch) {
  const std::size_t n = table.bins();
  std::vector<bool> bins(n, false);
  for (std::size_t i = 0; i < n; ++i)
    if (table.at(branch, i).a > 0)
      for (std::size_t j = i > 0 ? i - 1 : 0; j <= std::min(i + 1, n - 1); ++j) bins[j] = true;
  return bins;
}

/// The knife: the region's voxels on the swept stroke that are connected (26-neighbours, within
/// the surface) to the stroke's hits.
std::vector<std::uint64_t> knifeFrom(const std::vector<std::uint64_t>& hits, const CutRegion& region, const StrokeLine& line,
                                     const VoxelProjector& project, double halfWidth) {
  const lwv::LabelView& labels = region.labels;
  const lwv::Dims& d = labels.dims;
  auto onKnife = [&](std::uint64_t v) {
    const auto p = project(v);
    if (!p.visible) return false;
    const double radius = halfWidth / p.pixelWorld;
    return line.nearest(p.x, p.y, radius).distance <= radius;
  };
  std::vector<bool> seen(labels.size(), false);
  std::vector<std::uint64_t> knife;
  for (std::uint64_t h : hits)
    if (!seen[h]) seen[h] = true, knife.push_back(h);  // the hits seed the knife, wherever they lie in it
  for (std::size_t head = 0; head < knife.size(); ++head) {
    const std::uint64_t v = knife[head];
    const std::int64_t x = static_cast<std::int64_t>(v % d[0]), y = static_cast<std::int64_t>((v / d[0]) % d[1]),
                       z = static_cast<std::int64_t>(v / (std::uint64_t{d[0]} * d[1]));
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t nx = x + dx, ny = y + dy, nz = z + dz;
          if (nx < 0 || ny < 0 || nz < 0 || nx >= d[0] || ny >= d[1] || nz >= d[2]) continue;
          const auto n = static_cast<std::uint64_t>(nx + std::int64_t{d[0]} * (ny + std::int64_t{d[1]} * nz));
          if (seen[n] || !region.contains(n)) continue;
          seen[n] = true;
          if (onKnife(n)) knife.push_back(n);
        }
  }
  return knife;
}

struct ValueRange {
  double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  std::uint64_t argMin = 0, argMax = 0;
  void add(const lwv::VolumeView& volume, std::uint64_t v) {
    const double x = volume.valueAt(v);
    if (x < min) min = x, argMin = v;
    if (x > max) max = x, argMax = v;
  }
};

/// The two branches' records: the new one spans the moved voxels (its extremum their extreme
/// value in the cut branch's direction, its saddle the other end of their range); the cut one
/// keeps its critical points and what did not move.
void describe(BranchSplit& split, const lwv::VolumeView& volume, const BranchCut& cut) {
  ValueRange moved;
  for (std::uint64_t v : split.voxels) moved.add(volume, v);
  split.fromAfter = split.fromBefore;
  split.fromAfter.voxels = cut.kept;
  split.fromAfter.minValue = cut.keptMin, split.fromAfter.maxValue = cut.keptMax;
  lwv::BranchInfo& c = split.created;
  c.id = split.to;
  c.parent = split.from;
  c.kind = split.fromBefore.kind == lwv::BranchKind::Min ? lwv::BranchKind::Min : lwv::BranchKind::Max;
  const bool minimum = c.kind == lwv::BranchKind::Min;
  c.extremum = {minimum ? moved.argMin : moved.argMax, minimum ? moved.min : moved.max};
  c.saddle = {minimum ? moved.argMax : moved.argMin, minimum ? moved.max : moved.min};
  c.persistence = moved.max - moved.min;
  c.voxels = split.voxels.size();
  c.minValue = moved.min, c.maxValue = moved.max;
}

}  // namespace

std::shared_ptr<const BranchSplit> splitUnderStroke(const std::vector<lwv::PixelPoint>& stroke, RendererSession& renderer,
                                                    const lwv::TransferFunctionTable& table, const std::string& where) {
  const auto points = resampleStroke(stroke);
  double length = 0;
  for (std::size_t i = 1; i < points.size(); ++i) length += std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
  if (points.size() < 2 || length < 2.0) throw InputError(where, "a split needs a stroke across the region, at least 2 pixels long");
  const lwv::BranchList& branches = renderer.branches();
  if (branches.size() > std::numeric_limits<lwv::BranchId>::max())
    throw InputError(where, "no branch id is left for a new branch (" + std::to_string(branches.size()) + " branches)");
  const lwv::LabelView labels = renderer.labels();
  const StrokeHits hits = hitsUnder(renderer.trace(points), labels, where);
  const Bundle& bundle = renderer.bundle();
  if (hits.branch >= table.rows()) throw InputError(where, "the table has no row for branch " + std::to_string(hits.branch));
  const CutRegion region{labels, hits.branch, bundle.volume.view(), visibleBins(table, hits.branch)};
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t h : hits.voxels)
    if (region.contains(h)) seeds.push_back(h);
  const auto& spacing = bundle.volume.spacing;
  const VoxelProjector project(renderer.camera(), renderer.viewport(), labels.dims, spacing);
  const StrokeLine line(points);
  const double halfWidth = kKnifeHalfWidth * std::max({spacing[0], spacing[1], spacing[2]});
  const auto knife = knifeFrom(seeds, region, line, project, halfWidth);
  const auto sideOf = [&](std::uint64_t v) {
    const auto p = project(v);
    return p.visible ? line.nearest(p.x, p.y, 2.0 * (halfWidth + spacing[0] + spacing[1] + spacing[2]) / p.pixelWorld).side : 1;
  };
  const lwv::BranchInfo& cutBranchInfo = branches[hits.branch];
  BranchCut cut = cutBranch(region, knife, sideOf, cutBranchInfo.extremum.index);  // the extremum stays with its branch
  if (cut.moving.empty())
    throw InputError(where, "the stroke does not cut branch " + std::to_string(hits.branch) +
                                " in two: stroke across it, from one side of it to the other");
  auto split = std::make_shared<BranchSplit>();
  split->from = hits.branch;
  split->to = static_cast<lwv::BranchId>(branches.size());
  split->fromBefore = cutBranchInfo;
  split->voxels = std::move(cut.moving);
  describe(*split, bundle.volume.view(), cut);
  return split;
}

}  // namespace lwv::kernel
