// roll-up: a "Λ" (up, then down). Undoes the innermost drill-down.
#include <lwv/plugin.hpp>

#include "chevron.hpp"

namespace {

class RollUp : public lwv::GestureRecognizer {
 public:
  lwv::GestureInfo info() const override { return {"Roll up", "Draw a Λ: undo the innermost drill-down", {}}; }
  lwv::GestureResult recognize(const lwv::Stroke& stroke) const override { return lwv::gestures::recognizeChevron(stroke, -1); }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Gesture, RollUp, "roll-up", "1.0.0", "Λ: undo the innermost drill-down")
