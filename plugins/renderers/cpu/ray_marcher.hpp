// One primary ray through the volume: the sampling shared by render() and trace().
//
// The sampling, compositing, shading and classification rules are the host-and-device functions
// of renderers/common/march/ (ray_segments.hpp says how a ray is sampled), which the CUDA
// renderer's kernels call too; this class is how the CPU reads its data for them, and its own
// shortcuts that change no result: in an image (not a trace), a sample whose cell lies below
// every table is transparent without its loads, and rows without silhouette, lit sphere or
// widgets take a lean path.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <lwv/camera.hpp>
#include <lwv/renderer.hpp>

#include "cell_maxima.hpp"
#include "march/box_and_bricks.hpp"
#include "march/classification.hpp"
#include "march/ray_segments.hpp"
#include "march/shading.hpp"
#include "occupancy_grid.hpp"
#include "packed_voxels.hpp"
#include "step_table.hpp"
#include "transfer_table.hpp"
#include "voxel_values.hpp"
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
  bool labelTransparent = true;  // also label samples below every table's first opacity (traces)
  // The samples' colours are wanted (images). Traces want opacities only: shading that changes
  // nothing but the colour (Phong on a plain row) is skipped there; silhouettes and lit spheres,
  // which change the opacity too, are not. A stroke's inference traced 256 rays in 14 ms on the
  // chest, two thirds of it gradients for colours no one read.
  bool colour = true;
};

/// `Values`: where the scalars are read (voxel_values.hpp: the float copy or the scene's voxels
/// in place); `v` gives the grid, the spacing, the property and any precomputed float gradients.
template <typename Real, typename Values>
class RayMarcher {
 public:
  /// `labels`: one per voxel, or null (every voxel is branch 0). `packed`: the scalars with their
  /// precomputed gradients, `steps`: the step-corrected tables (both for float marching),
  /// `maxima`: the cells' largest scalars (cell-level skipping); each null or empty where not prepared.
  RayMarcher(const SampledVolume& v, const Values& values, const lwv::BranchId* labels, const PackedVoxels* packed,
             const StepTable* steps, const CellMaxima* maxima, const TableCopy& t, const OccupancyGrid& o, const MarchConfig& c)
      : v_(v), values_(values), labels_(labels), packed_(packed), steps_(steps), maxima_(maxima), t_(t), o_(o), c_(c), grid_(v) {
    voxel_ = std::min({v.spacing[0], v.spacing[1], v.spacing[2]});
    const auto lo = lwv::boxLow(v.dims), hi = lwv::boxHigh(v.dims);
    for (int a = 0; a < 3; ++a) {
      lo_[a] = static_cast<Real>(lo[static_cast<std::size_t>(a)]);
      hi_[a] = static_cast<Real>(hi[static_cast<std::size_t>(a)]);
      invSpacing_[a] = static_cast<Real>(1.0 / v.spacing[static_cast<std::size_t>(a)]);
    }
    earlyTermination_ = static_cast<Real>(c.earlyTermination);
    delta_ = static_cast<Real>(c.step * voxel_);
    invVoxel_ = static_cast<Real>(1.0 / voxel_);
    transparentBelow_ = static_cast<Real>(t.transparentBelow);
    // Cells below every table: skipped like empty bricks, where a sample's scalar and branch
    // are not wanted (images, not traces) and only nearest labels are in play.
    belowLevel_ = CellMaxima::levelFor(t.transparentBelow);
    cellSkipping_ = c.skipping && !c.labelTransparent && c.labelMode == lwv::LabelMode::Nearest && maxima &&
                    !maxima->empty() && belowLevel_ > 0;
    // Rows whose samples need no silhouette, lit sphere or widget: the lean path of classify().
    widgets_ = !v.property.empty() && !t.widgets.empty();
    plain_.resize(t.rows);
    for (std::size_t r = 0; r < t.rows; ++r)
      plain_[r] = !(t.styles[r].silhouette > 0.f) && !(c.shading && t.litSphereOf(static_cast<lwv::BranchId>(r)) >= 0) &&
                  !(widgets_ && !t.widgetMask.empty() && t.widgetMask[r] != 0);
  }

  /// One ray's progress through the volume (index space per world unit of t).
  struct RayState {
    Real o[3], d[3], toEye[3];
    RaySegments<Real> path;
    std::int64_t segments = 0, k = 0;  // segment count, next segment
    Real occupiedUntil = -1;  // samples before this ray parameter lie in the occupied brick found last
    Rgba4<Real> acc;
  };

  /// Marches the ray, calling visit(sample) for each sample taken (front to back); returns the
  /// accumulated premultiplied RGBA. visit returns nothing; counts samples in `samples`.
  template <typename Visit>
  Rgba4<Real> march(const lwv::Ray& ray, std::uint64_t& samples, Visit&& visit) const {
    RayState r;
    if (!begin(ray, r)) return r.acc;
    while (step(r, samples, visit)) {
    }
    return r.acc;
  }

  /// N rays at once, a sample of each in turn: the same samples and results as march() for
  /// each, but their independent memory loads and arithmetic chains overlap in the core.
  template <int N>
  void marchTogether(const lwv::Ray* rays, std::uint64_t& samples, Rgba4<Real>* out) const {
    const auto none = [](const MarchSample<Real>&) {};
    RayState r[N];
    bool running[N];
    int active = 0;
    for (int i = 0; i < N; ++i) active += (running[i] = begin(rays[i], r[i])) ? 1 : 0;
    while (active > 0) {
      for (int i = 0; i < N; ++i)
        if (running[i] && !(running[i] = step(r[i], samples, none))) --active;
    }
    for (int i = 0; i < N; ++i) out[i] = r[i].acc;
  }

 private:
  // Sets up the ray's state; false if it misses the box.
  bool begin(const lwv::Ray& ray, RayState& r) const {
    for (int a = 0; a < 3; ++a) {
      r.o[a] = static_cast<Real>(ray.origin[a] / v_.spacing[a]);
      r.d[a] = static_cast<Real>(ray.direction[a] / v_.spacing[a]);
      r.toEye[a] = static_cast<Real>(-ray.direction[a]);
    }
    if (!clipToBox(r.o, r.d, lo_, hi_, r.path.tEnter, r.path.tExit)) return false;
    r.path.delta = delta_;
    r.segments = r.path.count();
    return r.segments > 0;
  }

  // Takes the ray's next segment (or jumps over an empty brick); false when the ray is done.
  template <typename Visit>
  [[gnu::always_inline]] bool step(RayState& r, std::uint64_t& samples, Visit&& visit) const {
    const std::int64_t k = r.k++;
    if (k >= r.segments) return false;
    Real t, length;
    if (!r.path.at(k, t, length)) return false;
    const Real p[3] = {r.o[0] + t * r.d[0], r.o[1] + t * r.d[1], r.o[2] + t * r.d[2]};
    if (c_.skipping && !(t < r.occupiedUntil)) {
      bool occupied = false;
      const Real leave = brickExit(p, r.o, r.d, occupied);
      if (occupied) {
        r.occupiedUntil = leave;
      } else if (leave > t) {  // empty brick: resume at the first segment whose midpoint lies beyond it
        r.k = std::max(r.k, r.path.firstBeyond(leave));
        return true;
      }
    }
    ++samples;
    MarchSample<Real> s = classify(p, r.toEye, length == delta_);
    s.depth = t;
    if (!(s.opacity > 0)) {  // transparent: nothing to correct or composite
      s.visibility = 0;
      visit(s);
      return true;
    }
    const Real corrected = correctedOpacity(s.opacity, s.preCorrected, length, delta_, invVoxel_);
    rescalePremultiplied(s.premultiplied, s.opacity, corrected);
    s.opacity = corrected;
    s.visibility = compositeUnder(r.acc, s.premultiplied);
    visit(s);
    return r.acc.a < earlyTermination_;
  }

  // The ray parameter where the ray leaves the brick that p lies in, and whether that brick is
  // occupied.
  Real brickExit(const Real* p, const Real* o, const Real* d, bool& occupied) const {
    std::int64_t b[3];
    brickOf(p, o_.bricks().data(), OccupancyGrid::kBrick, b);
    occupied = o_.occupied(b[0], b[1], b[2]);
    return leaveBrick(b, OccupancyGrid::kBrick, o, d);
  }

  // The sample's scalar, branch, colour and opacity (shaded). The lean path — nearest labels and
  // a row without silhouette, lit sphere or widgets — is most samples of most scenes.
  // `regularStep`: the sample's segment is a whole step (all but a ray's last).
  [[gnu::always_inline]] MarchSample<Real> classify(const Real* p, const Real* toEye, bool regularStep) const {
    MarchSample<Real> s{};
    s.x = p[0];
    s.y = p[1];
    s.z = p[2];
    const Cell<Real> cell(grid_, p[0], p[1], p[2]);
    if (cellSkipping_ && maxima_->below(cell.base, belowLevel_)) {
      s.opacity = 0;  // every corner below every table's first opacity: no loads (no scalar either)
      s.preCorrected = 0;
      return s;
    }
    Real gradient[3] = {0, 0, 0};
    const bool packed = scalarAndGradient(cell, s.scalar, gradient);
    const bool nearestLabels = c_.labelMode == lwv::LabelMode::Nearest || !labels_;
    if (s.scalar < transparentBelow_ && c_.labelMode == lwv::LabelMode::Nearest) {
      s.opacity = 0;  // transparent in every branch: no lookup, no shading
      s.preCorrected = 0;
      if (c_.labelTransparent) s.branch = labelAt(cell);
      return s;
    }
    s.branch = labelAt(cell);
    const std::size_t row = std::min<std::size_t>(s.branch, t_.rows - 1);
    Rgba4<Real> c;
    if (nearestLabels && plain_[row]) {
      const bool stepTable = std::is_same_v<Real, float> && regularStep && steps_ && !steps_->empty();
      if (stepTable) {
        // The opacity is corrected already: the sample's opacity is final (march scales by 1).
        const Float4 e = steps_->lookup(row, static_cast<float>(s.scalar));
        c.r = e[0], c.g = e[1], c.b = e[2], c.a = e[3], c.corrected = e[3];
      } else {
        c = t_.lookup<Real>(s.branch, s.scalar);
      }
      if (c.a > 0 && c_.shading && c_.colour) {
        Real n[3], length;
        if (normalAt(p, cell, packed ? gradient : nullptr, n, length)) phong(n, length, toEye, 0, c);
      }
      s.preCorrected = c.corrected;
    } else {
      Real silhouette = 0;
      c = blended(s.branch, s.scalar, cell, nearestLabels, silhouette);
      const std::int32_t style = c_.shading ? t_.litSphereOf(s.branch) : -1;
      if (c.a > 0 && c_.shading) {
        Real n[3], length;
        if (normalAt(p, cell, packed ? gradient : nullptr, n, length)) {
          if (style >= 0)
            styleShade(n, length, c, style);
          else
            phong(n, length, toEye, silhouette, c);
        }
      }
      // Silhouettes and lit-sphere maps change the opacity after the lookup: correct it afresh.
      s.preCorrected = silhouette > 0 || style >= 0 ? Real(-1) : c.corrected;
    }
    s.opacity = std::clamp<Real>(c.a, 0, 1);
    s.premultiplied = {c.r * s.opacity, c.g * s.opacity, c.b * s.opacity, s.opacity};
    return s;
  }

  // The scalar at the cell, and with packed voxels (float marching) the interpolated
  // precomputed gradient too, which it then returns true for.
  [[gnu::always_inline]] bool scalarAndGradient(const Cell<Real>& cell, Real& scalar, Real* gradient) const {
    if constexpr (std::is_same_v<Real, float>) {
      if (packed_ && !packed_->empty()) {
        const Float4 q = PackedVoxels::decode(packed_->trilinear(cell));
        scalar = q[0];
        gradient[0] = q[1];
        gradient[1] = q[2];
        gradient[2] = q[3];
        return true;
      }
    }
    scalar = trilinearOf<Real>(values_, cell);
    return false;
  }

  // Colour and opacity from the branch tables (nearest label, or per corner — Weber et al.),
  // with the 2-D widgets over (scalar, property) where the scene has a property.
  Rgba4<Real> blended(lwv::BranchId branch, Real scalar, const Cell<Real>& cell, bool nearestLabels, Real& silhouette) const {
    const Real property = widgets_ ? trilinearField(v_.property.data(), cell) : Real(0);
    if (nearestLabels) return styled(branch, scalar, property, silhouette);
    Rgba4<Real> c;
    c.corrected = 0;
    for (int k = 0; k < 8; ++k) {
      Real sil = 0;
      const Rgba4<Real> e = styled(labels_[cell.base + cell.offset(k)], scalar, property, sil);
      const Real w = cell.weight(k);
      addCorner(c, e, w);
      silhouette += w * sil;
    }
    finishCorners(c);
    c.brightness = t_.brightness.empty() ? Real(1) : static_cast<Real>(t_.brightness[std::min<std::size_t>(branch, t_.rows - 1)]);
    return c;
  }

  // The label of the cell's corner nearest to the sample (on the upper border the cell's lower
  // corner is one voxel in, with weight 1 on the border voxel, which this then picks).
  [[gnu::always_inline]] lwv::BranchId labelAt(const Cell<Real>& cell) const {
    if (!labels_) return 0;
    const std::size_t i = cell.base + (nearestIsUpper(cell.fx) ? cell.sx : 0) + (nearestIsUpper(cell.fy) ? cell.sy : 0) +
                          (nearestIsUpper(cell.fz) ? cell.sz : 0);
    return labels_[i];
  }

  // The branch's table entry (its style already applied), its 2-D widgets, and its silhouette strength.
  Rgba4<Real> styled(lwv::BranchId branch, Real value, Real property, Real& silhouette) const {
    const std::size_t row = std::min<std::size_t>(branch, t_.rows - 1);
    silhouette = static_cast<Real>(std::clamp(t_.styles[row].silhouette, 0.f, 1.f));
    Rgba4<Real> c = t_.lookup<Real>(branch, value);
    if (widgets_) t_.blendWidgets(branch, value, property, c);
    return c;
  }

  // The gradient per world unit (precomputed and interpolated, or central differences of the
  // interpolated field) and its length; false where it is too short to give a normal.
  [[gnu::always_inline]] bool normalAt(const Real* p, const Cell<Real>& cell, const Real* packedGradient, Real* n, Real& length) const {
    std::array<Real, 3> g;
    if (packedGradient)
      g = {packedGradient[0], packedGradient[1], packedGradient[2]};
    else
      g = v_.gradients.empty() ? gradientOnTheFly(p) : interpolatedGradient(v_, cell);
    return worldNormal(g.data(), invSpacing_, n, length);
  }

  // Central differences of the interpolated field, half a voxel each way (rendering::sampleGradient's).
  std::array<Real, 3> gradientOnTheFly(const Real* p) const {
    const Real h = Real(0.5);
    const auto at = [&](Real x, Real y, Real z) { return trilinearOf<Real>(values_, Cell<Real>(grid_, x, y, z)); };
    return {at(p[0] + h, p[1], p[2]) - at(p[0] - h, p[1], p[2]), at(p[0], p[1] + h, p[2]) - at(p[0], p[1] - h, p[2]),
            at(p[0], p[1], p[2] + h) - at(p[0], p[1], p[2] - h)};
  }

  // Blinn–Phong with a headlight (light = view direction), two-sided, and the silhouette term.
  [[gnu::always_inline]] void phong(const Real* n, Real length, const Real* toEye, Real silhouette, Rgba4<Real>& c) const {
    phongShade(n, length, toEye, silhouette, static_cast<Real>(voxel_), c);
  }

  // Lit-sphere style: the map at the eye-space normal gives the colour (times the branch's
  // brightness, already in the table colour's place) and scales the opacity.
  void styleShade(const Real* n, Real length, Rgba4<Real>& c, std::int32_t style) const {
    const lwv::Image& map = t_.sphereMaps[static_cast<std::size_t>(style)];
    litSphereShade(n, length, c_.view.right, c_.view.up, c_.view.forward, map.rgba.data(), static_cast<int>(map.width), c);
  }

  const SampledVolume& v_;
  Values values_;
  const lwv::BranchId* labels_;
  const PackedVoxels* packed_;
  const StepTable* steps_;
  const CellMaxima* maxima_;
  const TableCopy& t_;
  const OccupancyGrid& o_;
  MarchConfig c_;
  CellGrid grid_;
  double voxel_;
  Real lo_[3], hi_[3];  // the box in index space
  Real invSpacing_[3];
  Real earlyTermination_, transparentBelow_;
  Real delta_, invVoxel_;  // the step in world units; 1 / the voxel length
  bool widgets_ = false;
  bool cellSkipping_ = false;
  std::uint32_t belowLevel_ = 0;
  std::vector<std::uint8_t> plain_;  // per row
};

}  // namespace lwv::cpu
