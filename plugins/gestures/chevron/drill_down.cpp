// drill-down: a "V" (down, then up). Hides and locks every branch but the selection; nested
// levels stack, roll-up undoes the innermost.
#include <lwv/plugin.hpp>

#include "chevron.hpp"

namespace {

class DrillDown : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override {
    return {"Drill down", "Draw a V: show only the selection (everything else is hidden and locked)", {}};
  }
  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override { return lwv::gestures::recognizeChevron(stroke, +1); }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, DrillDown, "drill-down", "1.0.0", "V: show only the selection")
