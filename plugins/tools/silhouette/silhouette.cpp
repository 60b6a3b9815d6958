// silhouette: adds (or removes) silhouettes on the branches under the stroke.
#include <algorithm>

#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class Silhouette : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    return {"Silhouette", "Add or remove silhouettes on the features under the stroke",
            {choiceParameter("mode", "Mode", {"add", "remove"}), strengthParameter(0.3)}};
  }

 protected:
  void paint(lwv::EditContext& context, const lwv::Inference& where) override {
    const double delta = (text("mode", "add") == "remove" ? -1.0 : 1.0) * number("strength", 0.3);
    for (lwv::BranchId b : where.branches) {
      lwv::BranchStyle style = context.table().style(b);
      style.silhouette = static_cast<float>(std::clamp(startStyle(context, b).silhouette + delta, 0.0, 1.0));  // once per stroke
      context.setStyle(b, style);
    }
  }
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, Silhouette, "silhouette", "1.0.0", "Add or remove silhouettes")
