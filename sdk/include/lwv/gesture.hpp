// lwv SDK — the gesture recognizer plugin interface (plugins/gestures/*).
//
// A recognizer only recognises: it is a pure function of the stroke, cheap enough to run on
// every sketched stroke. The kernel asks every recognizer, takes the most confident one above
// its threshold, and maps the gesture to its operation.
//
// Threading: recognize() may be called from any thread, concurrently; it must not keep state.
#pragma once

#include <string>
#include <vector>

#include <lwv/parameters.hpp>
#include <lwv/stroke.hpp>

namespace lwv {

struct GestureInfo {
  std::string label;        ///< e.g. "Pigtail"
  std::string description;  ///< the shape to draw and what it does
  std::vector<ParameterSpec> parameters;
};

struct GestureResult {
  double confidence = 0.0;  ///< [0,1]; 0 when the stroke is not this gesture
  std::string reason;       ///< why not (for logs and the editor), empty when recognised
  Stroke positional;        ///< the stroke's position for inference (e.g. straightened), may be empty
};

class GestureRecognizer {
 public:
  virtual ~GestureRecognizer() = default;
  virtual GestureInfo info() const = 0;
  /// Never throws for any stroke the kernel passes (it refuses empty and non-finite strokes
  /// before asking).
  virtual GestureResult recognize(const Stroke& stroke) const = 0;
};

}  // namespace lwv
