// What a pigtail's loop marks. A person circles the feature to remove and lets the tail trail
// off, across whatever lies beside it; so the loop, not the tail, says which feature is meant
// (a loop around a small vessel whose tail touched the main tree removed the whole tree while the
// shaft decided). The marked feature is the branch that fills most of what the loop shows and
// lies most inside it (the product of the two shares): a small feature circled whole beats a
// large one the loop only overlaps, a loop around a whole volume marks the volume rather than a
// lobe within it, and a loop drawn inside one large feature marks that feature.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <lwv/stroke_geometry.hpp>
#include <lwv/volume.hpp>

#include "render/renderer_session.hpp"

namespace lwv::kernel {

struct LoopTarget {
  lwv::BranchId branch = 0;
  double enclosed = 0;  ///< the share of the branch's visible footprint inside the loop
  /// The share of the view's shown pixels each branch fills (the marked one: at least what shows
  /// inside the loop, the two grids differ).
  std::map<lwv::BranchId, double> viewShares;
};

/// The branch the loop (a closed polygon in pixels) marks, among those that show inside it and
/// are not in `excluded` (locked ones); none if none of those shows inside it.
std::optional<LoopTarget> branchMarkedByLoop(RendererSession& renderer, const std::vector<lwv::geometry::Point>& loop,
                                             const std::set<lwv::BranchId>& excluded);

}  // namespace lwv::kernel
