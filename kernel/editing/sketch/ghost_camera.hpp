// The ghost view's camera (the arrow gesture, Guo & Yuan §4): it frames the ghost view's branches —
// the bounding box of their voxels — not the whole volume, so that its zoom and pan are about the
// feature the user pointed at. `view`'s angles, zoom and pan are the ghost view's own; zoom 1 fits
// the box's bounding sphere to the view's height, pan moves the target by that sphere's radius.
#pragma once

#include <array>
#include <set>

#include <lwv/camera.hpp>
#include <lwv/volume.hpp>

#include "render/session_view.hpp"

namespace lwv::kernel {

/// The index-space bounding box of the voxels labelled with any of `branches` (low, high); the
/// whole grid when none is.
std::pair<std::array<double, 3>, std::array<double, 3>> boundingBoxOf(const lwv::LabelView& labels, const std::set<lwv::BranchId>& branches);

lwv::Camera ghostCamera(const lwv::LabelView& labels, const std::set<lwv::BranchId>& branches, const std::array<double, 3>& spacing,
                        const SessionView& view);

}  // namespace lwv::kernel
