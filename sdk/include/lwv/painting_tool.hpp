// lwv SDK — a base class for painting tools: it gathers the stroke's points and, every few
// points, asks the context for inference on the recent part of the stroke and calls paint() with
// the result, so that an edit grows over what the stroke covers while the user paints (Guo & Yuan
// §6.3). The kernel feeds the points a pixel apart along the stroke's path, and its blend() is per
// stroke: strength is how far one stroke moves what it covers, however long or densely sampled the
// stroke. A tool that sets styles does the same through startStyle(): the style a branch had when
// this stroke first reached it. A tool that acts once per stroke (a selection) overrides finish().
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <lwv/tool.hpp>

namespace lwv {

class PaintingTool : public Tool {
 public:
  void begin(EditContext&, const ParameterValues& parameters, Scope scope) override {
    parameters_ = parameters;
    scope_ = scope;
    stroke_.points.clear();
    painted_ = 0;
    startStyles_.clear();
  }

  void addPoint(EditContext& context, const StrokePoint& point) override {
    if (!std::isfinite(point.x) || !std::isfinite(point.y)) return;
    stroke_.points.push_back(point);
    if (stroke_.points.size() - painted_ >= kEvery) paintRecent(context);
  }

  void end(EditContext& context) override {
    if (stroke_.points.size() > painted_ || stroke_.points.size() == 1) paintRecent(context);
    finish(context, stroke_);
  }

 protected:
  /// Apply the tool to what the recent stroke points hit (called every few points).
  virtual void paint(EditContext& context, const Inference& where) = 0;
  /// Called once at the end with the whole stroke.
  virtual void finish(EditContext&, const Stroke&) {}

  double number(const std::string& name, double fallback) const {
    const auto it = parameters_.find(name);
    return it != parameters_.end() && std::holds_alternative<double>(it->second) ? std::get<double>(it->second) : fallback;
  }
  std::string text(const std::string& name, const std::string& fallback) const {
    const auto it = parameters_.find(name);
    return it != parameters_.end() && std::holds_alternative<std::string>(it->second) ? std::get<std::string>(it->second)
                                                                                     : fallback;
  }
  std::array<float, 3> color(const std::string& name, std::array<float, 3> fallback) const {
    const auto it = parameters_.find(name);
    return it != parameters_.end() && std::holds_alternative<std::array<float, 3>>(it->second)
               ? std::get<std::array<float, 3>>(it->second)
               : fallback;
  }
  Scope scope() const { return scope_; }

  /// A branch's style when this stroke first reached it: a style tool sets start × its strength,
  /// never compounding over the stroke's paint steps.
  BranchStyle startStyle(const EditContext& context, BranchId branch) {
    for (const auto& [b, style] : startStyles_)
      if (b == branch) return style;
    startStyles_.emplace_back(branch, context.table().style(branch));
    return startStyles_.back().second;
  }

  static ParameterSpec strengthParameter(double fallback) {
    ParameterSpec s;
    s.name = "strength";
    s.label = "Strength";
    s.description = "How far one stroke moves what it covers (0–1), however long the stroke";
    s.type = ParameterType::Number;
    s.minValue = 0.0;
    s.maxValue = 1.0;
    s.defaultNumber = fallback;
    return s;
  }
  static ParameterSpec choiceParameter(const std::string& name, const std::string& label,
                                       std::vector<std::string> choices) {
    ParameterSpec s;
    s.name = name;
    s.label = label;
    s.type = ParameterType::Choice;
    s.defaultText = choices.front();
    s.choices = std::move(choices);
    return s;
  }

 private:
  static constexpr std::size_t kEvery = 4;   // points between two edits
  static constexpr std::size_t kWindow = 8;  // points each edit looks at

  void paintRecent(EditContext& context) {
    Stroke recent;
    const std::size_t from = stroke_.points.size() > kWindow ? stroke_.points.size() - kWindow : 0;
    recent.points.assign(stroke_.points.begin() + static_cast<std::ptrdiff_t>(from), stroke_.points.end());
    painted_ = stroke_.points.size();
    const Inference where = context.infer(recent, scope_);
    if (!where.empty()) paint(context, where);
  }

  ParameterValues parameters_;
  std::vector<std::pair<BranchId, BranchStyle>> startStyles_;
  Scope scope_ = Scope::Local;
  Stroke stroke_;
  std::size_t painted_ = 0;
};

}  // namespace lwv
