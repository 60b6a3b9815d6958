// The kernel's EditContext for one tool stroke: inference on the image rendered when the stroke
// began (graph-cut seeds, the renderer's ray traversal, working set, clusters), and edits of the
// document recorded in its open undo step. After every change the renderer receives the changed
// rows, so the next inference of the same stroke sees what the user sees.
#pragma once

#include <map>

#include <lwv/tool.hpp>

#include "editing/edit_document.hpp"
#include "editing/inference/seed_pixels.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

/// The painted points smoothed before inference (the paper's invisible stroke, §6.1).
std::vector<lwv::PixelPoint> smoothStroke(const std::vector<lwv::PixelPoint>& points);

/// Points closer than this (pixels) to the previous kept point of a stroke add nothing the image
/// can show, and are dropped before inference.
inline constexpr double kStrokeSpacing = 1.0;

/// The stroke at the image's resolution: the first point, each next point at least `spacing` from
/// the last one kept, and the last point. Every inference a stroke costs then follows its path's
/// length in pixels, not its point count (a million points along a short line cost what the line
/// does; they took minutes). Idempotent, so a session written back reads as the same strokes.
std::vector<lwv::PixelPoint> resampleStroke(const std::vector<lwv::PixelPoint>& points, double spacing = kStrokeSpacing);

/// Whether `next` is far enough from `last` to be kept (resampleStroke's rule, for strokes fed
/// point by point).
bool farEnough(const lwv::PixelPoint& last, const lwv::PixelPoint& next, double spacing = kStrokeSpacing);

/// How infer() finds the value ranges: clustering the seeds' samples (Guo & Yuan), or the relative
/// visibility histogram of the seeds' rays against the whole view (Luo, Maji & Dingliana).
enum class InferenceMode { Clusters, RelativeVisibility };

/// blend() is per stroke, as a brush's opacity is: within one stroke each entry moves toward the
/// target by the largest weight any part of the stroke gave it (rate × the entry's weight in the
/// inferred ranges), from where it stood when the stroke first touched its branch — never
/// compounded by the number of points or paint steps. A strength of 0.3 moves what the stroke
/// covers 30 % of the way, however long or densely sampled the stroke; a second stroke moves it
/// further.
class StrokeContext : public lwv::EditContext {
 public:
  /// `seeds.margin` is the brush: how far (pixels) around the stroke the seed region may grow.
  StrokeContext(EditDocument& document, const lwv::BranchList& branches, RendererSession& renderer, lwv::Image image,
                InferenceMode mode = InferenceMode::Clusters, SeedOptions seeds = {});

  const lwv::TransferFunctionTable& table() const override { return document_.table(); }
  const lwv::BranchList& branches() const override { return branches_; }
  lwv::Inference infer(const lwv::Stroke& stroke, lwv::Scope scope) override;
  void blend(const lwv::Inference& where, const std::array<float, 3>& color, double opacity, double rate) override;
  void setStyle(lwv::BranchId branch, const lwv::BranchStyle& style) override;
  void select(const std::vector<lwv::BranchId>& branches, lwv::SelectionMode mode) override;
  std::vector<lwv::BranchId> selection() const override;
  bool locked(lwv::BranchId branch) const override;

  /// Sends the rows changed so far to the renderer.
  void syncRenderer();

 private:
  /// A branch this stroke has blended: its row when the stroke first touched it, and the largest
  /// weight (signed, in relative-visibility mode) each bin has been given since.
  struct Painted {
    std::vector<lwv::Rgba> start;
    std::vector<double> weight;
  };
  Painted& painted(lwv::BranchId b);

  EditDocument& document_;
  const lwv::BranchList& branches_;
  std::map<lwv::BranchId, Painted> painted_;
  const std::vector<double>& globalHistogram();
  void blendByRelativeVisibility(const lwv::Inference& where, const std::array<float, 3>& color, double opacity, double rate);

  RendererSession& renderer_;
  lwv::Image image_;
  InferenceMode mode_;
  SeedOptions seeds_;
  std::vector<double> global_;  // H of the whole view, for this stroke (tables change as it paints)
};

}  // namespace lwv::kernel
