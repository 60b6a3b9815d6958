#include "session/operation_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/overloaded.hpp"
#include "editing/stroke_context.hpp"
#include "editing/sketch/sketch_operations.hpp"

namespace lwv::kernel {

namespace {

bool rowChanged(const lwv::TransferFunctionTable& a, const lwv::TransferFunctionTable& b, std::size_t r) {
  if (!(a.style(r) == b.style(r))) return true;
  return !std::equal(a.row(r), a.row(r) + a.bins(), b.row(r));
}

/// Branches whose membership of a set changed: selection, locks, groups, drill-down, ghost view.
std::set<lwv::BranchId> setChanges(const BranchSets& a, const BranchSets& b) {
  std::set<lwv::BranchId> out;
  auto differ = [&](const std::set<lwv::BranchId>& x, const std::set<lwv::BranchId>& y) {
    std::set_symmetric_difference(x.begin(), x.end(), y.begin(), y.end(), std::inserter(out, out.end()));
  };
  auto unionOf = [](const std::vector<std::set<lwv::BranchId>>& sets) {
    std::set<lwv::BranchId> all;
    for (const auto& s : sets) all.insert(s.begin(), s.end());
    return all;
  };
  differ(a.selection, b.selection);
  differ(a.locks, b.locks);
  differ(a.ghostView, b.ghostView);
  if (a.drillDown != b.drillDown) differ(unionOf(a.drillDown), unionOf(b.drillDown));
  std::set<lwv::BranchId> groupedA, groupedB;
  for (const auto& g : a.groups) groupedA.insert(g.begin(), g.end());
  for (const auto& g : b.groups) groupedB.insert(g.begin(), g.end());
  if (a.groups != b.groups) differ(groupedA, groupedB);
  if (a.groups != b.groups && groupedA == groupedB) out.insert(groupedA.begin(), groupedA.end());  // regrouped
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> changedBins(const lwv::TransferFunctionTable& before,
                                                             const lwv::TransferFunctionTable& after) {
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  const std::size_t rows = std::min(before.rows(), after.rows());
  for (std::size_t i = 0; i < after.bins(); ++i) {
    bool changed = false;
    for (std::size_t r = 0; r < rows && !changed; ++r) changed = !(before.at(r, i) == after.at(r, i));
    if (!changed) continue;
    if (!ranges.empty() && ranges.back().second + 1 == i) ranges.back().second = i;
    else ranges.emplace_back(i, i);
  }
  return ranges;
}

std::uint64_t changedPixels(const lwv::Image& a, const lwv::Image& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  std::uint64_t n = 0;
  for (std::size_t p = 0; p + 3 < a.rgba.size(); p += 4) {
    bool changed = false;
    for (int k = 0; k < 4; ++k) changed = changed || std::abs(a.rgba[p + k] - b.rgba[p + k]) > 1.f / 255.f;
    n += changed;
  }
  return n;
}

std::string kindOf(const SessionOperation& op) {
  return std::visit(Overloaded{
                        [](const ToolOperation& tool) { return tool.tool; },
                        [](const SketchOperation& sketch) {
                          return sketch.transfersStyle()   ? std::string("style-transfer")
                                 : sketch.gesture.empty() ? std::string("colored-line")
                                                          : sketch.gesture;
                        },
                        [](const AnnotateOperation&) { return std::string("annotate"); },
                        [](const SplitOperation&) { return std::string("split"); },
                        [](const ViewOperation&) { return std::string("view"); },
                        [](const SessionCommandType auto& command) { return std::string(command.kCommand); },
                    },
                    op);
}

std::string score(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", s);
  return buf;
}

/// Why a stroke changed nothing: what its rays see.
std::string whyNothingUnderStroke(const std::vector<lwv::PixelPoint>& stroke, const EditDocument& document, RendererSession& renderer) {
  std::vector<lwv::PixelPoint> pixels;
  for (const auto& p : resampleStroke(stroke)) pixels.push_back({std::floor(p.x) + 0.5, std::floor(p.y) + 0.5});
  std::set<lwv::BranchId> seen;
  for (const auto& t : renderer.trace(pixels))
    for (const auto& s : t.samples)
      if (s.visibility > 1e-4f) seen.insert(s.branch);
  if (seen.empty()) return "nothing visible under the stroke";
  std::string locked;
  bool allLocked = true;
  for (auto b : seen) {
    if (document.sets().locks.count(b)) locked += (locked.empty() ? "" : ", ") + std::to_string(b);
    else allLocked = false;
  }
  if (allLocked) return "only locked branches under the stroke (" + locked + ")";
  return "the stroke changed nothing: what it covers already looks so";
}

// How much of what the view showed a removal took away; half or more is a large removal, which
// the studio asks about before it acts (it judges by the removed branches' footprint, sampled:
// the two can differ by a little near the half). Empty without the image before (the studio's
// status bar).
std::string removalShare(const OperationReport& r, const OperationBefore& before) {
  std::uint64_t shown = 0;
  for (std::size_t p = 3; p < before.image.rgba.size(); p += 4) shown += before.image.rgba[p] > 1.f / 255.f;
  if (shown == 0) return "";
  const double share = std::min(1.0, static_cast<double>(r.pixels) / static_cast<double>(shown));
  char text[160];
  std::snprintf(text, sizeof text, "; it removed %.0f %% of what the view showed%s", 100 * share,
                share >= kLargeRemovalShare ? " (a large removal: the studio asks before it)" : "");
  return text;
}

// Whether the operation changed the document at all (its rows, sets, regions, notes, styles or
// 2-D widgets).
bool changedAnything(const OperationReport& r, const OperationBefore& before, const EditDocument& document) {
  return !r.branches.empty() || document.annotations() != before.annotations || !(document.litSpheres() == before.litSpheres) ||
         !(document.sets() == before.sets) || document.splits() != before.splits || !(document.widgets2D() == before.widgets2D);
}

std::string splitNote(const OperationBefore& before, const EditDocument& document) {
  if (document.splits().size() <= before.splits.size()) return "nothing was cut";
  const auto& s = *document.splits().back();
  return "cut branch " + std::to_string(s.from) + " in two: " + std::to_string(s.voxels.size()) + " of its voxels are branch " +
         std::to_string(s.to) + " now";
}

std::string sketchNote(const SketchOperation& op, bool changed, const OperationReport& r, const OperationBefore& before,
                       const EditDocument& document, RendererSession& renderer, const PluginHost& host) {
  if (op.gesture.empty() && !op.transfersStyle()) {
    const Recognition best = recognizeSketch(host, strokeThrough(op.points), "the sketch", 0.0);
    const std::string guess = best.gesture.empty() ? "none" : best.gesture + ", score " + score(best.confidence);
    return "not recognised as a gesture (best guess: " + guess + ", below " + score(kGestureThreshold) + "): drawn as a colored line" +
           (changed ? "" : "; " + whyNothingUnderStroke(op.points, document, renderer));
  }
  if (op.transfersStyle()) return changed ? "" : whyNothingUnderStroke(op.points, document, renderer);
  if (op.gesture == "pigtail" && changed) return "recognised as pigtail" + removalShare(r, before);
  return "recognised as " + op.gesture + (changed ? "" : "; " + whyNothingUnderStroke(op.points, document, renderer));
}

// Undo and redo by the stacks: an undone step may change nothing this report sees.
std::string undoNote(bool undo, const OperationBefore& before, const EditDocument& document) {
  const bool moved = undo ? document.undoSteps() < before.undoSteps : document.undoSteps() > before.undoSteps;
  return moved ? "" : undo ? "nothing to undo" : "nothing to redo";
}

std::string noteOf(const SessionOperation& op, const OperationReport& r, const OperationBefore& before, const EditDocument& document,
                   RendererSession& renderer, const PluginHost& host) {
  const bool changed = changedAnything(r, before, document);
  return std::visit(
      Overloaded{
          [&](const ViewOperation&) -> std::string { return "the camera of the operations after it"; },
          [&](const AnnotateOperation&) -> std::string { return changed ? "anchored at the most visible sample under the stroke" : ""; },
          [&](const SplitOperation&) { return splitNote(before, document); },
          [&](const SketchOperation& sketch) { return sketchNote(sketch, changed, r, before, document, renderer, host); },
          [&](const ToolOperation& tool) {
            if (changed) return std::string();
            if (tool.slice)  // (its points are voxels of the plane, not pixels: no rays to ask)
              return std::string("the stroke in the slice changed nothing: only locked branches under it, or what it covers already looks so");
            return whyNothingUnderStroke(tool.points, document, renderer);
          },
          [&](const UndoCommand&) { return undoNote(true, before, document); },
          [&](const RedoCommand&) { return undoNote(false, before, document); },
          [&](const SetTf2dCommand&) -> std::string {  // (the tables' rows are untouched: say what the widgets are now)
            if (!changed) return "changed nothing";
            return std::to_string(document.widgets2D().function.widgets.size()) + " 2-D widgets over " + propertyKey(document.widgets2D());
          },
          [&](const SessionCommandType auto&) -> std::string { return changed ? "" : "changed nothing"; },
      },
      op);
}

}  // namespace

OperationBefore captureBefore(const EditDocument& document, lwv::Image image) {
  return {document.table(), document.sets(), document.splits(), document.annotations(), document.litSpheres(), document.undoSteps(),
          std::move(image), document.widgets2D()};
}

OperationReport reportOperation(std::size_t index, const SessionOperation& op, const OperationBefore& before,
                                const EditDocument& document, RendererSession& renderer, const PluginHost& host,
                                const lwv::Image& after) {
  OperationReport r;
  r.index = index;
  r.kind = kindOf(op);
  const auto& table = document.table();
  std::set<lwv::BranchId> branches = setChanges(before.sets, document.sets());
  for (std::size_t b = 0; b < std::min(before.table.rows(), table.rows()); ++b)
    if (rowChanged(before.table, table, b)) branches.insert(static_cast<lwv::BranchId>(b));
  for (std::size_t b = before.table.rows(); b < table.rows(); ++b) branches.insert(static_cast<lwv::BranchId>(b));  // made by a split
  for (std::size_t b = table.rows(); b < before.table.rows(); ++b) branches.insert(static_cast<lwv::BranchId>(b));  // an undone split's
  if (document.splits().size() > before.splits.size()) branches.insert(document.splits().back()->from);
  if (document.splits().size() < before.splits.size()) branches.insert(before.splits.back()->from);  // an undone split: both
  r.branches.assign(branches.begin(), branches.end());
  r.bins = changedBins(before.table, table);
  if (!std::holds_alternative<ViewOperation>(op)) r.pixels = changedPixels(before.image, after);
  r.note = noteOf(op, r, before, document, renderer, host);
  return r;
}

std::string reportLine(const OperationReport& r) {
  std::ostringstream line;
  line << r.kind << ": ";
  if (r.branches.empty()) {
    line << "changed nothing";
  } else {
    line << (r.branches.size() == 1 ? "branch " : "branches ");
    for (std::size_t i = 0; i < r.branches.size(); ++i) line << (i ? ", " : "") << r.branches[i];
  }
  if (!r.note.empty()) line << " (" << r.note << ")";
  return line.str();
}

std::string reportJson(const std::vector<OperationReport>& operations) {
  std::string out = "{\"operations\":[\n";
  for (std::size_t i = 0; i < operations.size(); ++i) {
    const auto& r = operations[i];
    nlohmann::json bins = nlohmann::json::array();
    for (const auto& [lo, hi] : r.bins) bins.push_back({lo, hi});
    const nlohmann::json j{{"index", r.index}, {"kind", r.kind}, {"branches", r.branches}, {"bins", bins}, {"pixels", r.pixels}, {"note", r.note}};
    out += "  " + j.dump() + (i + 1 < operations.size() ? ",\n" : "\n");
  }
  return out + "]}\n";
}

}  // namespace lwv::kernel
