// Sketching (Guo & Yuan §4.1–4.3, Table 1): a sketched stroke is offered to every gesture
// recognizer plugin; the most confident one above the threshold names the gesture, whose
// operation the kernel applies when the stroke ends. A stroke that is no gesture is a colored
// line: it colours the features under it with its colour.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/stroke.hpp>

#include "editing/edit_document.hpp"
#include "editing/sketch/loop_target.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

struct Recognition {
  std::string gesture;  ///< a gesture plugin's name; empty for a colored line
  double confidence = 0.0;
  lwv::Stroke positional;  ///< where the operation applies (the recognizer's, or the stroke itself)
};

inline constexpr double kGestureThreshold = 0.6;

/// A stroke through image pixels, as sessions and the studio replay them: points 0.01 s apart,
/// full pressure.
lwv::Stroke strokeThrough(const std::vector<lwv::PixelPoint>& points);

/// Throws InputError naming `what` for a stroke that is neither gesture nor line: fewer than two
/// distinct points, a non-finite coordinate, more than 1 000 000 points.
Recognition recognizeSketch(const PluginHost& host, const lwv::Stroke& stroke, const std::string& what,
                            double threshold = kGestureThreshold);

/// What a pigtail removes when its loop marks a feature: that branch with the rest of its group
/// (never a locked one), and the share of the view's shown pixels they fill together.
struct PigtailRemoval {
  lwv::BranchId marked = 0;
  std::set<lwv::BranchId> branches;
  double viewShare = 0;
};

/// What a pigtail drawn as `drawn` would remove, before it acts (the studio outlines it and asks
/// before a large removal); none where its loop marks nothing (the pigtail then acts under its
/// straightened shaft).
std::optional<PigtailRemoval> pigtailRemoval(const EditDocument& document, RendererSession& renderer, const lwv::Stroke& drawn);

/// Applies a recognised sketch as one undo step. A gesture's positional stroke is straightened
/// first (straightenStroke: hybrid strokes, Fig. 6d). Arrow (a ghost view of the selection, or of the
/// feature under the shaft), pigtail (the features under it get opacity 0),
/// drill-down (hide and lock all but the selection — or the feature under the stroke when nothing
/// is selected), roll-up (undo the innermost drill-down), a colored line (colour the features
/// under it). Other gestures are refused by name.
void applySketch(const Recognition& recognition, const std::array<float, 3>& color, EditDocument& document,
                 const lwv::BranchList& branches, RendererSession& renderer, const std::string& what);

/// Style transfer by sketch (Table 1, §6.3.1): an arrow followed by two strokes, the first over the
/// source feature, the second over the destination. Each side is the working branch under its
/// stroke, widened to its group when it is grouped; the source's colour statistics are imposed on
/// the destination (transferStyle) as one undo step. Throws InputError naming `what` when a stroke
/// finds nothing visible, or source and destination are the same branches.
void applyStyleTransferSketch(const lwv::Stroke& source, const lwv::Stroke& destination, EditDocument& document,
                              const lwv::BranchList& branches, RendererSession& renderer, const std::string& what);

/// drill-down / roll-up on the document's sets and styles (also the session command "roll-up").
/// Roll-up first closes a ghost view, if one is open, then the innermost drill-down.
void drillDown(EditDocument& document, const std::set<lwv::BranchId>& keep);
bool rollUp(EditDocument& document);

/// Opens a ghost view of `branches`: they are ghosted in the main view and shown alone in the
/// ghost view (ghostViewTable).
void openGhostView(EditDocument& document, const std::set<lwv::BranchId>& branches);

/// The table the ghost view renders: its branches as they are without ghosting, everything else
/// hidden. Throws InputError naming `what` when no ghost view is open.
lwv::TransferFunctionTable ghostViewTable(const EditDocument& document, const std::string& what);

}  // namespace lwv::kernel
