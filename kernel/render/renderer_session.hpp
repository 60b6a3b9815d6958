// A renderer plugin bound to a bundle: the kernel's one place that calls renderer plugins, so
// every exception a plugin throws is caught here and becomes one InputError naming the renderer.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <lwv/renderer.hpp>

#include "bundle/bundle.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/split_scene.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "render/styles/lit_sphere.hpp"

namespace lwv::kernel {

class RendererSession {
 public:
  /// Creates the named renderer and hands it the bundle's volume, labels and branches. Throws
  /// InputError if the renderer is unknown, unavailable (with its reason) or fails. The bundle
  /// must outlive the session.
  /// `property` (one byte per voxel, kept by the caller while the session lives) is the second
  /// property of 2-D transfer functions, or null.
  RendererSession(const PluginHost& host, const std::string& rendererName, const Bundle& bundle,
                  const std::uint8_t* property = nullptr);

  /// Shows the bundle with these splits (the document's). When the regions changed, the renderer
  /// receives the new scene, and then needs the whole table: returns true, and the caller sends it
  /// with setTables(table). Throws InputError if the renderer fails.
  bool setSplits(const SplitLog& splits);
  /// The branches and labels drawn: the bundle's, with the splits applied.
  const lwv::BranchList& branches() const { return scene_.branches(); }
  lwv::LabelView labels() const { return scene_.labels(); }

  /// Sends the table; `changedRows` empty = all rows.
  void setTables(const lwv::TransferFunctionTable& table, const std::vector<lwv::BranchId>& changedRows = {});
  void setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings);
  /// The 2-D widgets. Throws InputError when the session has no property, or the renderer plugin
  /// predates ABI 1.1 or has no 2-D transfer functions.
  void setTransferFunction2D(const lwv::TransferFunction2D& function);
  /// The second property from now on: `values` one byte per voxel (kept by the caller while the
  /// session lives; null: none), the values of `key` (propertyKey: "gradient", "susan 4 10 0.75").
  /// The renderer receives the scene again: the caller then sends the table, as after setSplits;
  /// styles and the widgets asked for (showWidgets2D) are sent again here. Throws InputError.
  void setProperty(const std::uint8_t* values, const std::string& key);
  const std::string& propertyKey() const { return propertyKey_; }
  /// Shows a document's 2-D widgets: sent when what the renderer should draw changed, and drawn
  /// only over their own property — while the scene has another or none, the renderer draws none
  /// of them (a widget over SUSAN must not classify gradient magnitudes). Throws like
  /// setTransferFunction2D when widgets are to be drawn.
  void showWidgets2D(const TransferFunction2DSpec& widgets);
  /// Lit-sphere styles per branch under one light: maps generated (only for styles that changed)
  /// and handed to the renderer. Nothing is sent while the assignment is as last time; an empty
  /// one is sent only if styles were set before. Throws InputError like setTransferFunction2D.
  void setLitSpheres(const std::map<lwv::BranchId, LitSphereStyle>& styles, const lwv::Vec3& light);
  /// Renders the current view. With a cancel flag set (setCancelFlag) and raised meanwhile, the
  /// image may come back empty (0×0): the frame was cancelled.
  lwv::Image render(lwv::RenderStats* stats = nullptr);
  /// Whether render() keeps its last full-quality frame (image scale 1) with the view it shows,
  /// for recallOrRender(). Off by default: a command renders a view once (or times its frames).
  void rememberFullFrames(bool on);
  /// The current view's full-quality frame: the remembered one when nothing was sent since that
  /// could change it (no table, split, style, widget or property; the same camera, viewport and
  /// settings), else render()'s. A stroke begins on the frame the user sees, which the studio has
  /// just rendered (a second on the chest with the CPU renderer); renderers draw a function of
  /// what they were sent, so the remembered image is the one they would draw again.
  lwv::Image recallOrRender(lwv::RenderStats* stats = nullptr);
  /// The flag render() watches (checked per tile or slab by renderers of SDK ABI ≥ 1.4; older
  /// ones finish every frame); null: none. It must outlive the session or be reset first.
  void setCancelFlag(const std::atomic<bool>* cancel);
  std::vector<lwv::RayTrace> trace(const std::vector<lwv::PixelPoint>& pixels);

  const std::string& name() const { return name_; }
  const Bundle& bundle() const { return *bundle_; }
  /// The view last set (defaults until setView is called).
  const lwv::Camera& camera() const { return camera_; }
  const lwv::Viewport& viewport() const { return viewport_; }
  const lwv::RenderSettings& settings() const { return settings_; }

 private:
  template <typename F>
  auto guarded(const char* call, F&& f);

  enum class SceneChange { Everything, Labels };
  void sendScene(SceneChange change);
  /// Before anything is sent that may change what render() draws.
  void forgetFrame() { frame_.reset(); }

  struct RememberedFrame {
    lwv::Camera camera;
    lwv::Viewport viewport;
    lwv::RenderSettings settings;
    lwv::Image image;
    lwv::RenderStats stats;
  };
  std::optional<RememberedFrame> frame_;
  bool remember_ = false;

  std::string name_;
  std::shared_ptr<lwv::Renderer> renderer_;
  const Bundle* bundle_;
  SplitScene scene_;
  const std::uint8_t* property_ = nullptr;
  unsigned abiMinor_ = 0;
  SphereMapCache sphereMaps_;
  std::map<lwv::BranchId, LitSphereStyle> sentStyles_;
  lwv::Vec3 sentLight_{0, 0, 0};
  bool resendStyles_ = false;
  bool sceneStale_ = false;  ///< a scene the renderer failed to take: send it whole next time
  bool hasProperty_ = false;
  std::string propertyKey_;
  TransferFunction2DSpec wantedWidgets_;  ///< the last showWidgets2D's
  lwv::TransferFunction2D sentWidgets_;
  bool widgetsStale_ = false;  ///< a new scene: the widgets are sent again
  lwv::Camera camera_;
  lwv::Viewport viewport_;
  lwv::RenderSettings settings_;
};

}  // namespace lwv::kernel
