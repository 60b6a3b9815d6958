// The outline of the selected branches in a view: rays on a grid of every `step`-th pixel, each
// cell in when its most visible sample belongs to the selection; the outline is the cell edges
// between in and out (drawn dashed and moving: "marching ants"). The rays are many (32 000 for a
// 700×730 view, a quarter of a second on the chest with the CPU renderer): the view traces them
// on a worker (RenderView::updateOutline), through `trace`.
#pragma once

#include <QLineF>

#include <functional>
#include <set>
#include <vector>

#include <lwv/image.hpp>

#include "model/studio_document.hpp"

namespace lwv::studio {

using TraceFunction = std::function<std::vector<lwv::RayTrace>(const std::vector<lwv::PixelPoint>&)>;

/// The outline of `selection` in a width × height view whose rays `trace` follows, traced in
/// chunks of kOutlineChunk rays (each takes the engine on its own: a stroke's batch or a frame
/// goes between two); once `stop` says so, between two chunks, nothing more is traced and the
/// outline is empty.
std::vector<QLineF> selectionOutline(const TraceFunction& trace, int width, int height, const std::set<lwv::BranchId>& selection,
                                     int step = 4, const std::function<bool()>& stop = {});
inline constexpr std::size_t kOutlineChunk = 4096;

/// The same in the document's current view (GUI thread; it waits for the engine).
std::vector<QLineF> selectionOutline(StudioDocument& document, const std::set<lwv::BranchId>& selection, int step = 4);

}  // namespace lwv::studio
