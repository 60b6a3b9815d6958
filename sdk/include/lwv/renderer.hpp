// lwv SDK — the renderer plugin interface (plugins/renderers/*).
//
// A renderer turns the scene (volume, labels, branches) and the local transfer-function table
// into images, and reports the samples along chosen rays for feature inference, with exactly
// the sampling of its images. It owns its memory (host or device) and never sees the editing
// model.
//
// Threading: the kernel calls a renderer from one thread at a time (not always the same one: the
// studio renders on worker threads); a renderer may use threads internally. Only the cancel flag
// (ABI 1.4) is written by another thread while a call runs. Errors: calls throw lwv::PluginError (or another std::exception).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <lwv/branch.hpp>
#include <lwv/camera.hpp>
#include <lwv/image.hpp>
#include <lwv/error.hpp>
#include <lwv/host_device.hpp>
#include <lwv/transfer_function.hpp>
#include <lwv/transfer_function_2d.hpp>
#include <lwv/volume.hpp>

namespace lwv {

/// How the branch label of a sample is found. Nearest: the label of the nearest voxel (fast;
/// staircase at branch boundaries). Classified: each of the 8 corner voxels is classified with
/// its own branch's table, then RGBA is interpolated trilinearly (Weber et al.).
enum class LabelMode : std::uint8_t { Nearest = 0, Classified = 1 };

/// Gradients for shading: by central differences at each sample, or precomputed per voxel.
enum class GradientMode : std::uint8_t { OnTheFly = 0, Precomputed = 1 };

/// The knobs that trade speed for accuracy. Defaults are the interactive setting.
struct RenderSettings {
  double step = 0.5;                 ///< sampling distance in voxels (of the smallest spacing), > 0
  double imageScale = 1.0;           ///< render at this fraction of the viewport, then upscale; (0,1]
  double earlyTermination = 0.99;    ///< stop a ray at this accumulated alpha; ≥ 1 disables
  bool emptySpaceSkipping = true;    ///< skip bricks whose branches are transparent there
  LabelMode labelMode = LabelMode::Nearest;
  GradientMode gradientMode = GradientMode::OnTheFly;
  bool shading = true;               ///< Blinn–Phong with a headlight; gradients only when on
  bool referenceQuality = false;     ///< double precision, no skipping, no ERT (overrides above)
  unsigned threads = 0;              ///< worker threads; 0 = one per core. Never changes the image.
  std::array<float, 4> background{0.f, 0.f, 0.f, 0.f};  ///< straight RGBA composited behind
  friend bool operator==(const RenderSettings&, const RenderSettings&) = default;
};

/// Measurements of one render() call.
struct RenderStats {
  double milliseconds = 0.0;
  std::uint64_t rays = 0;
  std::uint64_t samples = 0;
  /// Table rows copied to the renderer's own memory since the previous render (a GPU renderer
  /// uploads only the rows a tool changed); renderers that do not count report 0.
  std::uint64_t tableRowsUploaded = 0;
  /// ABI 1.5: how the renderer holds the scene's voxels (the CPU renderer: "float" or "compact",
  /// chosen from the memory available), whether gradients are "precomputed" or "on the fly", and
  /// the bytes of its own it keeps for the voxels; empty and 0 where a renderer does not say.
  std::string voxelLayout;
  std::string gradients;
  std::uint64_t voxelBytes = 0;
};

/// Shading constants shared by renderers so that they agree (Blinn–Phong, headlight, two-sided).
struct ShadingModel {
  static constexpr double ambient = 0.3, diffuse = 0.7, specular = 0.25, shininess = 32.0;
  /// Silhouette term e = silhouetteEdge(|n·v|, |∇f| per voxel); colour × (1 − s·e), opacity ×
  /// (1 + 2·s·e), clamped to 1.
  static constexpr double silhouetteOpacityGain = 2.0;
  /// The rim: e rises (smoothstep) from 0 where |n·v| = rimStart to 1 where |n·v| = rimFull.
  static constexpr double silhouetteRimStart = 0.6, silhouetteRimFull = 0.15;
  /// The feature's boundary: e is scaled from 0 where the normalized value changes by boundaryStart
  /// per voxel to 1 where it changes by boundaryFull. Inside a feature the gradient is the
  /// stair-step of the data's quantisation (1/255 per voxel or so) or noise: no silhouette there,
  /// where (1 − |n·v|)² alone drew bands across the feature.
  static constexpr double silhouetteBoundaryStart = 0.02, silhouetteBoundaryFull = 0.1;

  template <typename Real>
  static LWV_HOST_DEVICE Real silhouetteEdge(Real ndotv, Real gradientPerVoxel) {
    const Real rim = clamp01((static_cast<Real>(silhouetteRimStart) - ndotv) /
                             static_cast<Real>(silhouetteRimStart - silhouetteRimFull));
    const Real boundary = clamp01((gradientPerVoxel - static_cast<Real>(silhouetteBoundaryStart)) /
                                  static_cast<Real>(silhouetteBoundaryFull - silhouetteBoundaryStart));
    return rim * rim * (3 - 2 * rim) * boundary;
  }
  template <typename Real>
  static LWV_HOST_DEVICE Real clamp01(Real x) {
    return x < 0 ? Real(0) : x > 1 ? Real(1) : x;
  }
  /// A ghosted branch keeps this fraction of its opacity at ghost factor 1.
  static constexpr double ghostOpacityAtFull = 0.1;
  /// Gradients shorter than this (normalized value per world unit) give no normal: unshaded.
  static constexpr double minGradient = 1e-6;
};

/// The volume's box in index space: [0, N−1] on each axis, except that an axis of one voxel is
/// given one voxel of thickness, [−0.5, 0.5], so that a single slice still renders.
inline std::array<double, 3> boxLow(const Dims& d) {
  return {d[0] == 1 ? -0.5 : 0.0, d[1] == 1 ? -0.5 : 0.0, d[2] == 1 ? -0.5 : 0.0};
}
inline std::array<double, 3> boxHigh(const Dims& d) {
  return {d[0] == 1 ? 0.5 : d[0] - 1.0, d[1] == 1 ? 0.5 : d[1] - 1.0, d[2] == 1 ? 0.5 : d[2] - 1.0};
}

/// What a renderer draws. The views stay valid and unchanged until the next setScene() call or
/// the renderer's destruction; `branches` likewise.
struct Scene {
  VolumeView volume;
  LabelView labels;
  const BranchList* branches = nullptr;
  /// ABI 1.1: the second property of 2-D transfer functions, one byte per voxel of the volume's
  /// grid (0..255 ↦ [0,1]), or null when the scene has none.
  const std::uint8_t* property = nullptr;
};

class Renderer {
 public:
  virtual ~Renderer() = default;

  /// Empty when the renderer can run on this machine; otherwise the reason (e.g. "no CUDA
  /// device"). Cheap; never throws. A renderer that is unavailable still loads.
  virtual std::string unavailableReason() const = 0;

  /// Replaces the scene. The table is reset to `table`'s contents by the next
  /// updateTransferFunctions() call, which the kernel makes before rendering.
  virtual void setScene(const Scene& scene) = 0;

  /// Takes the rows listed in `changedRows` from `table` (all rows when the list is empty or the
  /// table's shape changed). Lets a GPU renderer upload only what a tool edited.
  virtual void updateTransferFunctions(const TransferFunctionTable& table,
                                       const std::vector<BranchId>& changedRows) = 0;

  /// Camera, image size and quality knobs for the following render() and trace() calls.
  virtual void setView(const Camera& camera, const Viewport& viewport, const RenderSettings& settings) = 0;

  /// Renders the current scene. Same inputs and settings give bit-identical images whatever the
  /// number of threads.
  virtual Image render(RenderStats* stats) = 0;

  /// For each pixel, the samples along its primary ray, front to back, with the image's sampling.
  virtual std::vector<RayTrace> trace(const std::vector<PixelPoint>& pixels) = 0;

  /// ABI 1.1: the 2-D widgets (transfer_function_2d.hpp) over the scene's property, replacing
  /// any before; an empty function removes them. The kernel calls it only on plugins built
  /// against ABI ≥ 1.1 and only for scenes with a property. A renderer without 2-D transfer
  /// functions keeps this default, which refuses.
  virtual void updateTransferFunction2D(const TransferFunction2D& function) {
    if (!function.empty()) throw PluginError("this renderer has no 2-D transfer functions");
  }

  /// ABI 1.1: lit-sphere styles. `maps` are square sphere maps (premultiplied RGBA; eye space
  /// +x right, +y up, +z toward the viewer; pixel (i, j) at u = 2(i+½)/n − 1, v = 1 − 2(j+½)/n),
  /// `styleOfRow[b]` the map of branch b, or −1 for ordinary Phong shading (rows beyond the list:
  /// −1). With shading on, a styled sample takes its colour from its map at its eye-space normal
  /// (bilinear, the normal turned toward the viewer, clamped inside the disc) times the branch's
  /// brightness, and its opacity times the map's alpha; no Phong or silhouette term. In classified
  /// label mode the style is that of the sample's nearest label. A renderer without styles keeps
  /// this default, which refuses any style.
  virtual void updateLitSpheres(const std::vector<Image>& maps, const std::vector<std::int32_t>& styleOfRow) {
    (void)maps;
    for (auto s : styleOfRow)
      if (s >= 0) throw PluginError("this renderer has no lit-sphere styles");
  }

  /// ABI 1.2: the scene's labels and branches changed (a split, or its undo), its volume and
  /// property did not: a renderer may keep what it derived from the values (its copy of them,
  /// gradients, value ranges) and take only the labels. Same views' lifetime as setScene; the
  /// table is sent again afterwards, as after setScene — until then a label may name a row the old
  /// table lacks (a split's new branch): clamp row lookups, as for any table shorter than the
  /// labels. The default replaces the whole scene.
  virtual void updateLabels(const Scene& scene) { setScene(scene); }

  /// ABI 1.4: cooperative cancel. While `cancel` is set (non-null), render() reads it between
  /// tiles (or slabs, or kernel launches: the renderer's unit of work) and, once it reads true,
  /// stops and returns an empty image (0×0) — the caller asked for a newer frame and drops this
  /// one. trace() is never cancelled. The flag outlives the calls; null turns cancelling off. The
  /// default ignores it: the frame runs to its end, as before ABI 1.4.
  virtual void setCancelFlag(const std::atomic<bool>* cancel) { (void)cancel; }
};

}  // namespace lwv
