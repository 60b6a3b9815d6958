// What each operation of a session hit and changed (`lwv apply --report R.json`, ../shared/CLI.md):
// {"operations":[{"index","kind","branches":[ids],"bins":[[lo,hi],..],"pixels":N,"note":"..."}]}.
// Found by comparing the document and the image before and after the operation — not by asking
// the tool — so that it says what really changed. An operation that changed nothing has
// "branches":[] and a note saying why: nothing visible under its stroke, only locked branches
// there, an unrecognised gesture (with the best guess and its score), nothing to undo.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <lwv/image.hpp>

#include "editing/edit_document.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "session/session.hpp"

namespace lwv::kernel {

struct OperationReport {
  std::size_t index = 0;
  std::string kind;                                 ///< tool or gesture name ("colored-line"), command, annotate, split, view
  std::vector<lwv::BranchId> branches;              ///< whose row, style or regions changed (a split: both)
  std::vector<std::pair<std::size_t, std::size_t>> bins;  ///< changed table bins, as inclusive ranges (all branches)
  std::uint64_t pixels = 0;                         ///< image pixels that changed by more than 1/255
  std::string note;
};

/// A removal that takes away at least this share of what the view showed is large: the studio
/// asks before it, the report says so.
inline constexpr double kLargeRemovalShare = 0.5;

/// The document and image before an operation, to report on it afterwards.
struct OperationBefore {
  lwv::TransferFunctionTable table;
  BranchSets sets;
  SplitLog splits;
  std::vector<Annotation> annotations;
  LitSphereAssignment litSpheres;
  std::size_t undoSteps = 0;
  lwv::Image image;
  TransferFunction2DSpec widgets2D;
};

/// `image`: the view before the operation (the image after the one before it: one render each).
OperationBefore captureBefore(const EditDocument& document, lwv::Image image);

/// The report of operation `index` (`operation`), now applied, against what was before it;
/// `after` is the view now.
OperationReport reportOperation(std::size_t index, const SessionOperation& operation, const OperationBefore& before,
                                const EditDocument& document, RendererSession& renderer, const PluginHost& host,
                                const lwv::Image& after);

/// The report of one operation as one line of text (the studio's status bar): its kind, the
/// branches it changed or "changed nothing", and its note.
std::string reportLine(const OperationReport& report);

/// The report as JSON text (one operation per line).
std::string reportJson(const std::vector<OperationReport>& operations);

}  // namespace lwv::kernel
