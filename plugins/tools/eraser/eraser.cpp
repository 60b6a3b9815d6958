// eraser: decreases (or increases) the visibility of the features under the stroke.
#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class Eraser : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    return {"Eraser", "Make the features under the stroke less (or more) visible",
            {choiceParameter("mode", "Mode", {"decrease", "increase"}), strengthParameter(0.4)}};
  }

 protected:
  void paint(lwv::EditContext& context, const lwv::Inference& where) override {
    const bool increase = text("mode", "decrease") == "increase";
    context.blend(where, {-1.f, -1.f, -1.f}, increase ? 1.0 : 0.0, number("strength", 0.4) * (increase ? 0.25 : 1.0));
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, Eraser, "eraser", "1.0.0", "Decrease or increase visibility")
