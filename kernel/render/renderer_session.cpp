#include "render/renderer_session.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

template <typename F>
auto RendererSession::guarded(const char* call, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("renderer '" + name_ + "'", std::string(call) + " failed: " + e.what());
  } catch (...) {
    throw InputError("renderer '" + name_ + "'", std::string(call) + " failed");
  }
}

RendererSession::RendererSession(const PluginHost& host, const std::string& rendererName, const Bundle& bundle,
                                 const std::uint8_t* property)
    : name_(rendererName), bundle_(&bundle), scene_(bundle), hasProperty_(property != nullptr) {
  renderer_ = host.create<lwv::PluginKind::Renderer>(rendererName);
  if (const PluginRecord* record = host.find(lwv::PluginKind::Renderer, rendererName)) abiMinor_ = record->abiMinor;
  const std::string why = guarded("unavailableReason", [&] { return renderer_->unavailableReason(); });
  if (!why.empty()) throw InputError("renderer '" + name_ + "'", "unavailable: " + why);
  if (abiMinor_ >= 1) property_ = property;  // Scene::property is ABI 1.1
  sendScene(SceneChange::Everything);
}

void RendererSession::sendScene(SceneChange change) {
  lwv::Scene scene;
  scene.volume = bundle_->volume.view();
  scene.labels = scene_.labels();
  scene.branches = &scene_.branches();
  scene.property = property_;
  forgetFrame();
  if (change == SceneChange::Labels) {  // ABI 1.2: the renderer keeps what it made of the values
    guarded("updateLabels", [&] {
      renderer_->updateLabels(scene);
      return 0;
    });
    return;
  }
  guarded("setScene", [&] {
    renderer_->setScene(scene);
    return 0;
  });
  widgetsStale_ = true;
}

void RendererSession::setProperty(const std::uint8_t* values, const std::string& key) {
  if (abiMinor_ < 1) throw InputError("renderer '" + name_ + "'", "built against SDK ABI 1.0, which has no 2-D transfer functions");
  property_ = values, hasProperty_ = values != nullptr, propertyKey_ = values ? key : std::string();
  sendScene(SceneChange::Everything);
  resendStyles_ = !sentStyles_.empty();
  showWidgets2D(wantedWidgets_);
}

void RendererSession::showWidgets2D(const TransferFunction2DSpec& widgets) {
  wantedWidgets_ = widgets;
  lwv::TransferFunction2D drawn;
  if (hasProperty_ && propertyKey_ == kernel::propertyKey(widgets)) drawn = widgets.function;
  const auto& a = drawn.widgets;
  const auto& b = sentWidgets_.widgets;
  const bool same = a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), sameWidget);
  if (same && (!widgetsStale_ || a.empty())) {
    widgetsStale_ = false;
    return;
  }
  setTransferFunction2D(drawn);
  sentWidgets_ = std::move(drawn);
  widgetsStale_ = false;
}

bool RendererSession::setSplits(const SplitLog& splits) {
  const SplitLog previous = scene_.applied();
  try {
    if (!scene_.sync(splits) && !sceneStale_) return false;
  } catch (const std::invalid_argument& e) {
    throw InputError("the splits", e.what());
  }
  try {
    sendScene(sceneStale_ ? SceneChange::Everything : abiMinor_ >= 2 ? SceneChange::Labels : SceneChange::Everything);
  } catch (...) {  // the renderer did not take them: the regions stay as they were, and are sent whole next time
    scene_.sync(previous);
    sceneStale_ = true;
    throw;
  }
  sceneStale_ = false;
  resendStyles_ = !sentStyles_.empty();  // the rows changed: a styled scene is sent its styles again
  return true;
}

void RendererSession::setTables(const lwv::TransferFunctionTable& table, const std::vector<lwv::BranchId>& changedRows) {
  forgetFrame();
  guarded("updateTransferFunctions", [&] {
    renderer_->updateTransferFunctions(table, changedRows);
    return 0;
  });
}

void RendererSession::setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings) {
  // Camera::roll was appended in ABI 1.3: an older renderer reads the rest of the camera and
  // would draw a rolled view unrolled, so it is refused rather than shown wrong.
  if (camera.roll != 0.0 && abiMinor_ < 3)
    throw InputError("renderer '" + name_ + "'", "built against SDK ABI 1." + std::to_string(abiMinor_) +
                                                     ", which has no camera roll (the view presets need ABI 1.3)");
  try {
    guarded("setView", [&] {
      renderer_->setView(camera, viewport, settings);
      return 0;
    });
  } catch (...) {
    forgetFrame();  // a plugin that threw may have taken part of the view: nothing is recalled after
    throw;
  }
  camera_ = camera, viewport_ = viewport, settings_ = settings;
}

void RendererSession::setTransferFunction2D(const lwv::TransferFunction2D& function) {
  const std::string what = "renderer '" + name_ + "'";
  if (abiMinor_ < 1) throw InputError(what, "built against SDK ABI 1.0, which has no 2-D transfer functions");
  if (!hasProperty_ && !function.empty()) throw InputError(what, "2-D transfer functions need the scene's second property");
  forgetFrame();
  guarded("updateTransferFunction2D", [&] {
    renderer_->updateTransferFunction2D(function);
    return 0;
  });
}

void RendererSession::setLitSpheres(const std::map<lwv::BranchId, LitSphereStyle>& styles, const lwv::Vec3& light) {
  if (!resendStyles_ && styles == sentStyles_ && light == sentLight_) return;
  if (styles.empty() && sentStyles_.empty()) {
    sentLight_ = light;
    return;
  }
  const std::string what = "renderer '" + name_ + "'";
  if (abiMinor_ < 1) throw InputError(what, "built against SDK ABI 1.0, which has no lit-sphere styles");
  std::vector<LitSphereStyle> distinct;
  std::vector<std::int32_t> ofRow(scene_.branches().size(), -1);
  for (const auto& [branch, style] : styles) {
    if (branch >= ofRow.size()) continue;
    auto it = std::find(distinct.begin(), distinct.end(), style);
    if (it == distinct.end()) it = distinct.insert(distinct.end(), style);
    ofRow[branch] = static_cast<std::int32_t>(it - distinct.begin());
  }
  const auto& maps = sphereMaps_.maps(distinct, light);
  forgetFrame();
  guarded("updateLitSpheres", [&] {
    renderer_->updateLitSpheres(maps, ofRow);
    return 0;
  });
  sentStyles_ = styles;
  sentLight_ = light;
  resendStyles_ = false;
}

lwv::Image RendererSession::render(lwv::RenderStats* stats) {
  lwv::RenderStats rendered;
  lwv::Image image = guarded("render", [&] { return renderer_->render(&rendered); });
  // The contract: nothing non-finite reaches a pixel, whatever a plugin does. Tested on the bits
  // (an all-ones exponent), which the compiler vectorises: 0.3 ms a 700×730 frame, not 1.1.
  for (float& c : image.rgba) c = (std::bit_cast<std::uint32_t>(c) & 0x7f800000u) == 0x7f800000u ? 0.f : c;
  if (stats) *stats = rendered;
  const bool full = settings_.imageScale >= 1.0 || settings_.referenceQuality;
  if (remember_ && full && image.width != 0) frame_ = RememberedFrame{camera_, viewport_, settings_, image, rendered};
  return image;
}

void RendererSession::rememberFullFrames(bool on) {
  remember_ = on;
  if (!on) forgetFrame();
}

lwv::Image RendererSession::recallOrRender(lwv::RenderStats* stats) {
  if (frame_ && frame_->camera == camera_ && frame_->viewport == viewport_ && frame_->settings == settings_) {
    if (stats) *stats = frame_->stats;
    return frame_->image;
  }
  return render(stats);
}

void RendererSession::setCancelFlag(const std::atomic<bool>* cancel) {
  if (abiMinor_ < 4) return;  // Renderer::setCancelFlag is ABI 1.4: an older vtable has no such slot
  guarded("setCancelFlag", [&] {
    renderer_->setCancelFlag(cancel);
    return 0;
  });
}

std::vector<lwv::RayTrace> RendererSession::trace(const std::vector<lwv::PixelPoint>& pixels) {
  return guarded("trace", [&] { return renderer_->trace(pixels); });
}

}  // namespace lwv::kernel
