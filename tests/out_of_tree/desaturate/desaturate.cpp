// desaturate: greys out the features under the stroke — each stroke sample moves their colours
// toward their own grey (same luminance) by the strength.
#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class Desaturate : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    return {"Desaturate", "Grey out the features under the stroke", {strengthParameter(0.5)}};
  }

 protected:
  void paint(lwv::EditContext& context, const lwv::Inference& where) override {
    // The mean colour of the working branch's visible entries, turned grey, is the target.
    const lwv::Rgba* row = context.table().row(where.workingBranch);
    double r = 0, g = 0, b = 0, weight = 0;
    for (std::size_t i = 0; i < context.table().bins(); ++i) {
      r += row[i].r * row[i].a, g += row[i].g * row[i].a, b += row[i].b * row[i].a, weight += row[i].a;
    }
    if (weight <= 0) return;
    const float grey = static_cast<float>((0.2126 * r + 0.7152 * g + 0.0722 * b) / weight);
    context.blend(where, {grey, grey, grey}, -1.0, number("strength", 0.5));
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, Desaturate, "desaturate", "1.0.0", "Grey out features")
