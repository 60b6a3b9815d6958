#include "editing/sketch/sketch_operations.hpp"

#include <cmath>

#include "core/common/input_error.hpp"
#include "editing/stroke_context.hpp"
#include "editing/style_transfer.hpp"
#include "editing/sketch/loop_target.hpp"
#include "editing/sketch/straighten.hpp"

namespace lwv::kernel {

lwv::Stroke strokeThrough(const std::vector<lwv::PixelPoint>& points) {
  lwv::Stroke stroke;
  for (std::size_t i = 0; i < points.size(); ++i) stroke.points.push_back({points[i].x, points[i].y, 0.01 * static_cast<double>(i), 1});
  return stroke;
}

Recognition recognizeSketch(const PluginHost& host, const lwv::Stroke& stroke, const std::string& what, double threshold) {
  if (stroke.points.size() > 1000000) throw InputError(what, "the stroke has more than 1 000 000 points");
  for (std::size_t i = 0; i < stroke.points.size(); ++i)
    if (!std::isfinite(stroke.points[i].x) || !std::isfinite(stroke.points[i].y))
      throw InputError(what, "point " + std::to_string(i) + " of the stroke is not finite");
  bool distinct = false;
  for (std::size_t i = 1; i < stroke.points.size() && !distinct; ++i)
    distinct = stroke.points[i].x != stroke.points[0].x || stroke.points[i].y != stroke.points[0].y;
  if (!distinct) throw InputError(what, "the stroke needs at least two distinct points");

  Recognition best;
  for (const auto& name : host.names(lwv::PluginKind::Gesture)) {
    lwv::GestureResult r;
    try {
      r = host.create<lwv::PluginKind::Gesture>(name)->recognize(stroke);
    } catch (const std::exception& e) {
      throw InputError("gesture plugin '" + name + "'", std::string("recognize failed: ") + e.what());
    }
    if (std::isfinite(r.confidence) && r.confidence >= threshold && r.confidence > best.confidence)
      best = {name, r.confidence, r.positional.points.empty() ? stroke : r.positional};
  }
  if (best.gesture.empty()) best.positional = stroke;
  return best;
}

void drillDown(EditDocument& doc, const std::set<lwv::BranchId>& keep) {
  std::set<lwv::BranchId> level;  // what this level hid and locked, so that roll-up restores exactly that
  BranchSets& sets = doc.mutableSets();
  for (lwv::BranchId b = 0; b < doc.table().rows(); ++b) {
    if (keep.count(b) || (doc.table().style(b).hidden && sets.locks.count(b))) continue;
    level.insert(b);
    doc.style(b).hidden = true;
    sets.locks.insert(b);
  }
  sets.drillDown.push_back(level);
}

void openGhostView(EditDocument& doc, const std::set<lwv::BranchId>& branches) {
  BranchSets& sets = doc.mutableSets();
  for (auto b : branches) {
    if (b >= doc.table().rows()) continue;
    sets.ghostBefore.emplace(b, doc.table().style(b).ghost);
    sets.ghostView.insert(b);
    doc.style(b).ghost = 1.f;
  }
}

lwv::TransferFunctionTable ghostViewTable(const EditDocument& doc, const std::string& what) {
  const BranchSets& sets = doc.sets();
  if (sets.ghostView.empty()) throw InputError(what, "no ghost view is open (draw an arrow over the selection)");
  lwv::TransferFunctionTable t = doc.table();
  for (lwv::BranchId b = 0; b < t.rows(); ++b) {
    if (sets.ghostView.count(b)) t.style(b).ghost = sets.ghostBefore.count(b) ? sets.ghostBefore.at(b) : 0.f;
    else t.style(b).hidden = true;
  }
  return t;
}

bool rollUp(EditDocument& doc) {
  BranchSets& sets = doc.mutableSets();
  if (!sets.ghostView.empty()) {
    for (auto [b, ghost] : sets.ghostBefore) doc.style(b).ghost = ghost;
    sets.ghostView.clear();
    sets.ghostBefore.clear();
    return true;
  }
  if (sets.drillDown.empty()) return false;
  for (lwv::BranchId b : sets.drillDown.back()) {
    doc.style(b).hidden = false;
    sets.locks.erase(b);
  }
  sets.drillDown.pop_back();
  return true;
}

namespace {

// What a selection gesture acts on: the selection, or — when nothing is selected — the working
// branch under the stroke. Throws InputError naming `what` when there is neither.
std::set<lwv::BranchId> selectionOrFeatureUnder(const EditDocument& doc, StrokeContext& context, const lwv::Stroke& stroke,
                                                const std::string& what) {
  if (!doc.sets().selection.empty()) return doc.sets().selection;
  const auto under = context.infer(stroke, lwv::Scope::Local);
  if (under.empty()) throw InputError(what, "nothing selected and nothing visible under the stroke");
  return {under.workingBranch};
}

// The working branch under a stroke, with the rest of its group.
std::set<lwv::BranchId> featureOrGroupUnder(const EditDocument& doc, StrokeContext& context, const lwv::Stroke& stroke,
                                            const std::string& what) {
  const auto under = context.infer(stroke, lwv::Scope::Local);
  if (under.empty()) throw InputError(what, "nothing visible under the stroke");
  if (const auto* group = doc.sets().groupOf(under.workingBranch)) return *group;
  return {under.workingBranch};
}

// What a pigtail removes: the feature its loop marks (loop_target.hpp), with the rest of its
// group, never a locked branch. A pigtail whose loop marks nothing acts under its straightened
// shaft, as the paper's hybrid strokes do.
std::set<lwv::BranchId> pigtailTargets(const EditDocument& doc, StrokeContext& context, RendererSession& renderer,
                                       const lwv::Stroke& drawn, const lwv::Stroke& shaft) {
  if (const auto removal = pigtailRemoval(doc, renderer, drawn)) return removal->branches;
  const auto under = context.infer(shaft, lwv::Scope::Local);
  return {under.branches.begin(), under.branches.end()};
}

}  // namespace

std::optional<PigtailRemoval> pigtailRemoval(const EditDocument& document, RendererSession& renderer, const lwv::Stroke& drawn) {
  const BranchSets& sets = document.sets();
  const auto marked = branchMarkedByLoop(renderer, largestLoop(drawn), sets.locks);
  if (!marked) return std::nullopt;
  PigtailRemoval removal;
  removal.marked = marked->branch;
  removal.branches.insert(marked->branch);
  if (const auto* group = sets.groupOf(marked->branch))
    for (lwv::BranchId b : *group)
      if (!sets.locks.count(b)) removal.branches.insert(b);
  for (lwv::BranchId b : removal.branches)
    if (const auto it = marked->viewShares.find(b); it != marked->viewShares.end()) removal.viewShare += it->second;
  return removal;
}

void applyStyleTransferSketch(const lwv::Stroke& source, const lwv::Stroke& destination, EditDocument& doc,
                              const lwv::BranchList& branches, RendererSession& renderer, const std::string& what) {
  StrokeContext context(doc, branches, renderer, renderer.recallOrRender());
  const auto from = featureOrGroupUnder(doc, context, straightenStroke(source), what + ": the source stroke");
  const auto to = featureOrGroupUnder(doc, context, straightenStroke(destination), what + ": the destination stroke");
  if (from == to) throw InputError(what, "source and destination strokes mark the same feature");
  doc.beginEdit("style transfer");
  transferStyle(doc, from, to);
  doc.endEdit();
  context.syncRenderer();
}

void applySketch(const Recognition& recognised, const std::array<float, 3>& color, EditDocument& doc,
                 const lwv::BranchList& branches, RendererSession& renderer, const std::string& what) {
  Recognition rec = recognised;
  if (!rec.gesture.empty()) rec.positional = straightenStroke(rec.positional);
  StrokeContext context(doc, branches, renderer, renderer.recallOrRender());
  doc.beginEdit(rec.gesture.empty() ? "colored line" : rec.gesture);
  try {
    if (rec.gesture == "roll-up") {
      if (!rollUp(doc)) throw InputError(what, "roll-up: there is no drill-down to roll up");
    } else if (rec.gesture == "drill-down") {
      drillDown(doc, selectionOrFeatureUnder(doc, context, rec.positional, what + ": drill-down"));
    } else if (rec.gesture == "arrow") {
      openGhostView(doc, selectionOrFeatureUnder(doc, context, rec.positional, what + ": arrow"));
    } else if (rec.gesture == "pigtail") {
      // The marked branches become fully transparent — the whole branch, not just the value
      // range seen, so that no shell of the feature is left; colours stay for a later eraser
      // stroke that brings them back.
      for (lwv::BranchId b : pigtailTargets(doc, context, renderer, recognised.positional, rec.positional)) {
        lwv::Rgba* row = doc.row(b);
        for (std::size_t i = 0; i < doc.table().bins(); ++i) row[i].a = 0.f;
      }
    } else if (rec.gesture.empty()) {
      context.blend(context.infer(rec.positional, lwv::Scope::Local), color, -1.0, 1.0);
    } else {
      throw InputError(what, "the gesture '" + rec.gesture + "' has no operation in this lwv");
    }
  } catch (...) {
    doc.cancelEdit();
    context.syncRenderer();
    throw;
  }
  doc.endEdit();
  context.syncRenderer();
}

}  // namespace lwv::kernel
