// The outline of the selected branches in the current view: rays on a grid of every `step`-th
// pixel, each cell in when its most visible sample belongs to the selection; the outline is the
// cell edges between in and out (drawn dashed and moving: "marching ants").
#pragma once

#include <QLineF>

#include <set>
#include <vector>

#include "model/studio_document.hpp"

namespace lwv::studio {

std::vector<QLineF> selectionOutline(StudioDocument& document, const std::set<lwv::BranchId>& selection, int step = 4);

}  // namespace lwv::studio
