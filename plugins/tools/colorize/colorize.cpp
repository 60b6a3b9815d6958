// colorize: paints the features under the stroke with a colour, blended in CIE L*a*b*.
#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class Colorize : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    lwv::ParameterSpec color;
    color.name = "color";
    color.label = "Colour";
    color.description = "Linear RGB the features move toward";
    color.type = lwv::ParameterType::Color;
    color.defaultColor = {1.f, 0.2f, 0.1f};
    return {"Colorize", "Paint the features under the stroke with a colour", {color, strengthParameter(0.3)}};
  }

 protected:
  void paint(lwv::EditContext& context, const lwv::Inference& where) override {
    context.blend(where, color("color", {1.f, 0.2f, 0.1f}), -1.0, number("strength", 0.3));
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, Colorize, "colorize", "1.0.0", "Paint features with a colour")
