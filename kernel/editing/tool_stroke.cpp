#include "editing/tool_stroke.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

ToolStroke::ToolStroke(const ToolStrokeOptions& op, const PluginHost& host, EditDocument& doc, RendererSession& renderer)
    : name_(op.tool), slice_(op.slice), dims_(renderer.bundle().volume.dims), document_(doc) {
  const lwv::Scope scope = op.scope.value_or(doc.sets().groups.empty() ? lwv::Scope::Local : lwv::Scope::Group);
  tool_ = host.create<lwv::PluginKind::Tool>(op.tool);
  if (slice_) {  // read off the slice: no image to render
    checkSlicePoints(dims_, *slice_, {}, "tool '" + name_ + "'");
    context_ = std::make_unique<SliceStrokeContext>(doc, renderer, *slice_, std::max(0.5, static_cast<double>(op.brush)));
  } else {
    SeedOptions seeds;
    seeds.margin = op.brush;
    context_ = std::make_unique<StrokeContext>(doc, renderer.branches(), renderer, renderer.recallOrRender(),
                                               op.relativeVisibility ? InferenceMode::RelativeVisibility : InferenceMode::Clusters,
                                               seeds);
  }
  doc.beginEdit(op.tool);
  open_ = true;
  try {
    tool_->begin(*context_, op.parameters, scope);
  } catch (const std::exception& e) {
    fail(e);
  }
}

ToolStroke::~ToolStroke() {
  if (!open_) return;
  document_.cancelEdit();
  context_->syncRenderer();
}

void ToolStroke::fail(const std::exception& e) {
  document_.cancelEdit();
  context_->syncRenderer();
  open_ = false;
  throw InputError("tool '" + name_ + "'", e.what());
}

void ToolStroke::add(const lwv::PixelPoint& p) {
  if (!open_) throw InputError("tool '" + name_ + "'", "the stroke is already finished");
  if (slice_) {
    try {
      checkSlicePoints(dims_, *slice_, {p}, "the slice");
    } catch (const InputError& e) {
      fail(std::runtime_error(e.what()));
    }
  }
  if (!inputs_.empty() && !farEnough(inputs_.back(), p)) {
    pending_ = p;  // adds nothing the image can show, unless it is where the stroke ends
    return;
  }
  pending_.reset();
  take(p);
}

void ToolStroke::take(const lwv::PixelPoint& p) {
  inputs_.push_back(p);
  for (const auto& q : path_.advance(p)) feed(q);  // a pixel apart along the path, however it was sampled
}

std::vector<lwv::PixelPoint> ToolStroke::points() const {
  std::vector<lwv::PixelPoint> out = inputs_;
  if (pending_ && !(pending_->x == inputs_.back().x && pending_->y == inputs_.back().y)) out.push_back(*pending_);
  return out;
}

void ToolStroke::feed(const lwv::PixelPoint& p) {
  try {
    tool_->addPoint(*context_, {p.x, p.y, 0.01 * static_cast<double>(fed_), 1.0});
  } catch (const std::exception& e) {
    fail(e);
  }
  ++fed_;
}

void ToolStroke::finish() {
  if (!open_) throw InputError("tool '" + name_ + "'", "the stroke is already finished");
  if (pending_ && !(pending_->x == inputs_.back().x && pending_->y == inputs_.back().y)) take(*pending_);
  pending_.reset();
  if (const auto end = path_.finish()) feed(*end);  // where the pen lifted
  try {
    tool_->end(*context_);
  } catch (const std::exception& e) {
    fail(e);
  }
  open_ = false;
  document_.endEdit();
  context_->syncRenderer();
}

}  // namespace lwv::kernel
