// brightness: makes the branches under the stroke brighter or darker.
#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class Brightness : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    return {"Brightness", "Make the features under the stroke brighter or darker",
            {choiceParameter("mode", "Mode", {"brighter", "darker"}), strengthParameter(0.2)}};
  }

 protected:
  void paint(lwv::EditContext& context, const lwv::Inference& where) override {
    const double factor = text("mode", "brighter") == "darker" ? 1.0 - number("strength", 0.2) : 1.0 + number("strength", 0.2);
    for (lwv::BranchId b : where.branches) {
      lwv::BranchStyle style = context.table().style(b);
      style.brightness = static_cast<float>(startStyle(context, b).brightness * factor);  // once per stroke
      context.setStyle(b, style);
    }
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, Brightness, "brightness", "1.0.0", "Brighter or darker features")
