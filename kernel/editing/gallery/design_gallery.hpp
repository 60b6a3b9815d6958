// The transfer-function design gallery ("Transfer function design gallery", after the VPT
// extension): the highest peaks of the 1-D histogram become bumps of a transfer function; six
// candidates, each with one bump lowered, are rendered as thumbnails; the chosen one is refined
// by iterations that each vary one bump's height over six candidates. Thumbnails render
// progressively (coarse to fine) and stop when two successive frames differ by less than an RMSE
// threshold in grey values.
#pragma once

#include <array>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/volume.hpp>

#include "render/renderer_session.hpp"
#include "render/transfer_function_spec.hpp"

namespace lwv::kernel {

struct GalleryBump {
  double center = 0;  ///< normalized value, [0,1]
  double height = 1;  ///< opacity accumulated through `thickness` voxels of the material, [0,1]
  std::array<float, 3> color{1, 1, 1};
  /// The material's typical path length in voxels (≥ 1): the TF's opacity per voxel is
  /// 1 − (1 − height)^(1/thickness), so a height means the same on thin and thick materials.
  /// 1 (the VPT paper's bumps): the height is the opacity per voxel.
  double thickness = 1;
  bool background = false;  ///< the peak that fills the grid's border (starts transparent)
};

/// The opacity per voxel of path length that accumulates `height` over `thickness` voxels.
double opacityPerVoxel(double height, double thickness);

struct GalleryOptions {
  std::size_t peaks = 6;
  double minSeparation = 0.06;  ///< peaks closer than this (normalized value) to a higher one are dropped
  double bumpWidth = 0.05;
  double lowered = 0.3;         ///< the first iteration's lowered opacity
  double heightStep = 0.2;      ///< refinement: candidate j has height 1 − j · step (down to 0: the bump gone)
};

/// Positions (normalized, ascending) of the highest peaks of the 256-bin histogram, smoothed with
/// weights 1-2-1; a peak within minSeparation of a higher one is suppressed.
std::vector<double> histogramPeaks(const lwv::VolumeView& volume, const GalleryOptions& options = {});

/// `count` colours of distinct hues (the first six as the VPT gallery's), saturated and light
/// enough to read over black.
std::vector<std::array<float, 3>> distinctColors(std::size_t count);

/// Bumps at the peaks, each in its own colour, at full height.
std::vector<GalleryBump> bumpsAt(const std::vector<double>& peaks);

/// The piecewise-linear spec of bumps: a flat top over half the width, zero between bumps.
TransferFunctionSpec specOf(const std::vector<GalleryBump>& bumps, const GalleryOptions& options = {});

/// The first iteration: one candidate per bump, that bump lowered to `options.lowered`.
std::vector<std::vector<GalleryBump>> firstCandidates(const std::vector<GalleryBump>& bumps, const GalleryOptions& options = {});

/// A refinement: six candidates of `chosen` with bump `bump`'s height 1, 1 − step, …, 1 − 5·step.
std::vector<std::vector<GalleryBump>> refineCandidates(const std::vector<GalleryBump>& chosen, std::size_t bump,
                                                       const GalleryOptions& options = {});

/// Root mean square difference of two images' premultiplied RGB (over black), all three channels,
/// in [0,1]. Images of different sizes: 1.
double imageRmse(const lwv::Image& a, const lwv::Image& b);

/// Root mean square difference of two images' grey values (Rec. 709 luma of premultiplied RGB
/// over black), in [0,1]. Images of different sizes: 1.
double greyRmse(const lwv::Image& a, const lwv::Image& b);

struct ProgressiveResult {
  lwv::Image image;
  int frames = 0;
  double lastRmse = 1.0;
};

/// Renders with the renderer's current tables and view, coarse to fine (image scale and step), and
/// stops once two successive frames are closer than `rmseThreshold` (or the finest is reached).
ProgressiveResult renderProgressively(RendererSession& renderer, double rmseThreshold);

}  // namespace lwv::kernel
