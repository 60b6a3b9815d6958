// A tool stroke fed point by point (issue 23 item 2: the stroke's lifecycle in the editing layer,
// which the session format and the studio both drive; session/session.hpp makes its options
// from a session operation).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lwv/parameters.hpp>
#include <lwv/tool.hpp>

#include "editing/edit_document.hpp"
#include "editing/slice_stroke.hpp"
#include "editing/stroke_context.hpp"
#include "editing/stroke_path.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::kernel {

/// What a stroke is made with besides its points.
struct ToolStrokeOptions {
  std::string tool;                   ///< the tool plugin's name
  lwv::ParameterValues parameters;    ///< checked against the tool's declared parameters
  std::optional<lwv::Scope> scope;    ///< default: group if a group exists, else local
  int brush = 0;                      ///< pixels around the stroke that seed the inference
  bool relativeVisibility = false;    ///< inference by relative visibility (else by clusters)
  /// A stroke painted in a slice (editing/slice_stroke.hpp): its points are in the plane's voxel
  /// coordinates, `brush` is the radius in voxels, and what it covers is read off the labels there
  /// (nothing rendered; relativeVisibility does not apply). None: a stroke in the image.
  std::optional<SlicePlane> slice;
};

/// One tool stroke fed point by point (the studio, while the user paints; sessions, from their
/// points): begin on construction, add() per point, finish() closes the undo step; destroying an
/// unfinished stroke cancels it exactly. The tool receives the stroke as a path: points a pixel
/// apart along it (editing/stroke_path.hpp, 0.01 s apart in time), so that the same path sampled
/// by 2 points or by 200 has the same effect, and its cost follows its length.
class ToolStroke {
 public:
  ToolStroke(const ToolStrokeOptions& options, const PluginHost& host, EditDocument& document, RendererSession& renderer);
  ~ToolStroke();
  ToolStroke(const ToolStroke&) = delete;
  ToolStroke& operator=(const ToolStroke&) = delete;
  void add(const lwv::PixelPoint& point);
  void finish();
  /// The stroke's points as given, those less than a pixel from the one before dropped
  /// (resampleStroke's rule, so that a session written from them replays the same stroke), and the
  /// point where it ends: what a session records of it.
  std::vector<lwv::PixelPoint> points() const;

 private:
  void fail(const std::exception& e);
  void take(const lwv::PixelPoint& point);
  void feed(const lwv::PixelPoint& point);
  std::optional<lwv::PixelPoint> pending_;  ///< the latest point too close to be taken (taken by finish if last)
  std::vector<lwv::PixelPoint> inputs_;
  StrokePath path_;
  std::size_t fed_ = 0;
  std::string name_;
  std::optional<SlicePlane> slice_;
  const lwv::Dims dims_;
  EditDocument& document_;
  std::shared_ptr<lwv::Tool> tool_;
  std::unique_ptr<StrokeContext> context_;
  bool open_ = false;
};

}  // namespace lwv::kernel
