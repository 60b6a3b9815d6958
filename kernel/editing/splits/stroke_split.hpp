// A split stroke (the session's {"split":[[x,y],...]}, the studio's Split mode): the user strokes
// across the visible region of a branch where topology could not tell two features apart, and the
// branch is cut in 3-D along the stroke into two branches.
//
// - The branch: the one the stroke's rays see most (the sum of their samples' visibility).
// - The region cut: the branch's visible voxels, those whose value its row of the table does not
//   make transparent (a bin of nonzero opacity, or beside one: lookups interpolate). What else the
//   branch holds (the background noise of a root branch) stays with it, on both sides.
// - The knife: the stroke swept along the view rays (a ruled surface), kept to the part of the
//   region that is connected, within the surface, to the stroke's visible hits, so that a hidden
//   part of the same branch behind it is not cut. Its voxels are those whose centre lies within
//   0.6 of the largest voxel spacing of the surface (what a 6-connected path cannot step over).
// - The sides: branch_cut's geodesic growth from the knife. The side it closes off first becomes
//   the new branch, the next id, unless it holds the branch's extremum; the rest keeps the id.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <lwv/image.hpp>

#include "render/renderer_session.hpp"
#include "render/split_scene.hpp"

namespace lwv::kernel {

/// Thickness of the knife: voxel centres within this many (largest) voxel spacings of the surface.
inline constexpr double kKnifeHalfWidth = 0.6;

/// The split the stroke asks for, in the renderer's current view and regions (its splits
/// included), with the branches' transfer functions of `table`. Throws InputError naming `where` when nothing is visible under the stroke, the
/// stroke is shorter than two pixels, it leaves one side empty (it does not cross the region), or
/// no branch id is left.
std::shared_ptr<const BranchSplit> splitUnderStroke(const std::vector<lwv::PixelPoint>& stroke, RendererSession& renderer,
                                                    const lwv::TransferFunctionTable& table, const std::string& where);

}  // namespace lwv::kernel
