// magic-wand: selects the features under the stroke (create, extend or remove a selection).
#include <lwv/painting_tool.hpp>
#include <lwv/plugin.hpp>

namespace {

class MagicWand : public lwv::PaintingTool {
 public:
  lwv::ToolInfo info() const override {
    return {"Magic wand", "Select the features under the stroke", {choiceParameter("mode", "Mode", {"create", "extend", "remove"})}};
  }

 protected:
  void paint(lwv::EditContext&, const lwv::Inference& where) override {
    hit_.insert(hit_.end(), where.branches.begin(), where.branches.end());
  }
  void finish(lwv::EditContext& context, const lwv::Stroke&) override {
    const std::string mode = text("mode", "create");
    context.select(hit_, mode == "remove" ? lwv::SelectionMode::Remove
                                          : (mode == "extend" ? lwv::SelectionMode::Add : lwv::SelectionMode::Replace));
    hit_.clear();
  }

 private:
  std::vector<lwv::BranchId> hit_;
};

}  // namespace

LWV_PLUGIN(lwv::PluginKind::Tool, MagicWand, "magic-wand", "1.0.0", "Select features by painting over them")
