// A tool stroke painted in a slice view (issue 27 item 6): the same tool plugins, but what a
// stroke covers is read off the slice, not off the rendered image — the voxels of the plane within
// the brush of the stroke's path, and the branches they are labelled with. The tool's blends,
// styles and selections go through the ordinary StrokeContext (one undo step per stroke); only
// infer() differs, and nothing is rendered or traced.
#pragma once

#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/tool.hpp>
#include <lwv/volume.hpp>

#include "editing/edit_document.hpp"
#include "editing/slice_plane.hpp"
#include "editing/stroke_context.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

/// Throws InputError naming `where` unless the plane lies in the grid and every point within it
/// (u in [0, dims[u] − 1], from the first voxel's centre to the last's; likewise v).
void checkSlicePoints(const lwv::Dims& dims, const SlicePlane& plane, const std::vector<lwv::PixelPoint>& points,
                      const std::string& where);

/// The voxels of the plane (linear indices, ascending) whose centres lie within `radius` voxels of
/// the polyline through `points` (one point: a disc).
std::vector<std::uint64_t> sliceFootprint(const lwv::Dims& dims, const SlicePlane& plane, const std::vector<lwv::PixelPoint>& points,
                                          double radius);

/// What a stroke in a slice is about: the branches labelling `voxels`, locked ones left out. The
/// working branch is the one with the most of them; the working set is every branch covered
/// (local scope: a slice stroke acts on what it covers), with their groups (group scope) or every
/// unlocked branch (global). Each covered branch's value ranges are the clusters of its covered
/// voxels' normalized values (kernel::clusterValues, each voxel of weight 1); a branch the scope
/// added gets the clusters of all covered voxels.
lwv::Inference inferFromVoxels(const lwv::VolumeView& volume, const lwv::LabelView& labels, const std::vector<std::uint64_t>& voxels,
                               const std::set<lwv::BranchId>& locks, const std::vector<std::set<lwv::BranchId>>& groups,
                               lwv::Scope scope, std::size_t branchCount);

/// The EditContext of a slice stroke: infer() reads the plane under the stroke's recent points
/// (the brush `radius` in voxels) through the renderer session's labels (the document's splits
/// included); the rest is StrokeContext's.
class SliceStrokeContext : public StrokeContext {
 public:
  SliceStrokeContext(EditDocument& document, RendererSession& renderer, SlicePlane plane, double radius);
  lwv::Inference infer(const lwv::Stroke& stroke, lwv::Scope scope) override;

 private:
  EditDocument& edits_;
  RendererSession& scene_;
  SlicePlane plane_;
  double radius_;
};

}  // namespace lwv::kernel
