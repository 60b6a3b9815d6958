// The materials a gallery shows: the histogram's peaks as bumps, with the background told apart
// (the peak that fills the grid's border: air around a scan, the empty space of a simulation) and
// each material's typical path length measured, so that an opacity means the same on a thin shell
// and on a thick core. lwv renders opacity per voxel of path length: without that scaling a bump
// at 0.3 is opaque through any material a few voxels thick, which is why the VPT paper's lowered
// bumps leave most thumbnails alike (issue 26).
#pragma once

#include <lwv/volume.hpp>

#include "features/background.hpp"
#include "editing/gallery/design_gallery.hpp"

namespace lwv::kernel {

/// The mean path length through each bump's voxels (those whose value lies within the bump):
/// 2 · volume / surface (a slab of thickness t gives t), from face counts between voxel classes,
/// clamped to [1, the grid's largest side].
std::vector<double> materialThickness(const lwv::VolumeView& volume, const std::vector<double>& centers, double bumpWidth);

/// The bumps of the reveal gallery: the background (height 0, flagged) where the border has one,
/// then up to `options.peaks + 6` further histogram peaks outside the background's interval,
/// ascending, each with its own colour and its measured thickness.
std::vector<GalleryBump> materialBumps(const lwv::VolumeView& volume, const GalleryOptions& options = {});

}  // namespace lwv::kernel
