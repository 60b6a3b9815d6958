// What the studio edits: one bundle, its local transfer functions with exact undo, the camera, and
// the session that records every operation (with a view entry whenever the camera moved between
// two), so that saving writes a session `lwv apply` replays to the same tables. Every operation
// goes through the kernel's session code (applyOperation / ToolStroke), the same path as `lwv
// apply`. GUI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

#include <lwv/image.hpp>
#include <lwv/renderer.hpp>

#include "bundle/bundle.hpp"
#include "editing/edit_document.hpp"
#include "plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "session/operation_report.hpp"
#include "session/session.hpp"
#include "sketch/sketch_operations.hpp"

namespace lwv::studio {

class StudioDocument : public QObject {
  Q_OBJECT

 public:
  explicit StudioDocument(const kernel::PluginHost& host, QObject* parent = nullptr);
  ~StudioDocument() override;

  const kernel::PluginHost& host() const { return host_; }
  bool isOpen() const { return bundle_ != nullptr; }
  /// Starts a fresh document on `bundle` (the default transfer function, an empty session) with
  /// the named renderer, or the first available of cuda, cpu when empty. Throws InputError and
  /// keeps the current document when the renderer cannot start.
  void open(std::shared_ptr<const kernel::Bundle> bundle, const QString& bundlePath, const QString& renderer = {});
  const kernel::Bundle& bundle() const { return *bundle_; }
  QString bundlePath() const { return bundlePath_; }
  const kernel::EditDocument& edits() const { return *edits_; }
  /// The branches shown: the bundle's with the document's splits (the branch list, the TF plot).
  const lwv::BranchList& branches() const { return renderer_->branches(); }

  QString rendererName() const;
  /// Switches renderer; throws InputError (naming the renderer and why) and keeps the old one.
  void setRenderer(const QString& name);
  /// A further renderer on the same bundle (for a ghost-view window); throws InputError.
  std::unique_ptr<kernel::RendererSession> makeRenderer() const;

  const kernel::SessionView& view() const { return view_; }
  void setView(const kernel::SessionView& view);
  lwv::Camera camera() const;
  lwv::RenderSettings settings() const { return settings_; }
  void setSettings(const lwv::RenderSettings& settings);

  /// Renders the current view at `imageScale` of its size (coarse while the user drags the
  /// camera); annotations drawn. The image keeps the renderer's premultiplied RGBA.
  lwv::Image render(double imageScale = 1.0, lwv::RenderStats* stats = nullptr);
  /// The rays under pixels of the current view, at full quality.
  std::vector<lwv::RayTrace> trace(const std::vector<lwv::PixelPoint>& pixels);

  /// Applies one operation as one undo step and records it; returns what it changed (the
  /// report of `lwv apply --report`, without the changed pixels: no image is rendered for it).
  /// Throws InputError with nothing changed.
  kernel::OperationReport apply(const kernel::SessionOperation& operation);
  /// What a pigtail of these points would remove, before it acts (sketch_operations.hpp).
  std::optional<kernel::PigtailRemoval> pigtailTarget(const std::vector<lwv::PixelPoint>& points);

  /// Interactive painting: a tool stroke fed point by point while the user drags.
  void beginToolStroke(const kernel::SessionOperation& tool);
  void addToolPoint(const lwv::PixelPoint& point);
  void finishToolStroke();
  void cancelToolStroke();
  bool toolStrokeInProgress() const { return stroke_ != nullptr; }

  /// The session so far: {"version":1,"bundle":PATH,"operations":[...]}.
  std::string sessionText() const;
  /// Writes the session atomically (temp + rename); clears the modified flag and the autosave.
  void saveSession(const QString& path);
  /// Replays a session onto a fresh document of the open bundle; on any error, throws InputError
  /// and nothing changes.
  void loadSession(const QString& path);
  /// Replays a session text (the same as loadSession; for recovery).
  void replaySession(const std::string& text, const QString& what);
  bool isModified() const { return modified_; }
  QString sessionPath() const { return sessionPath_; }

  /// Where the session is written after every operation, so a crash loses nothing:
  /// $LWV_STUDIO_AUTOSAVE_DIR, else the app's data folder, one file per bundle.
  QString autosavePath() const;
  void discardAutosave();

 signals:
  void opened();
  /// The tables, sets or annotations changed (re-render, refresh the panels).
  void changed();
  void viewChanged();
  void modifiedChanged(bool modified);
  void rendererChanged(const QString& name);

 private:
  void syncView(double imageScale);
  void record(const kernel::SessionOperation& operation);
  void autosave();
  void setModified(bool modified);

  const kernel::PluginHost& host_;
  std::shared_ptr<const kernel::Bundle> bundle_;
  QString bundlePath_, sessionPath_;
  std::unique_ptr<kernel::EditDocument> edits_;
  std::unique_ptr<kernel::RendererSession> renderer_;
  std::unique_ptr<kernel::ToolStroke> stroke_;
  kernel::SessionOperation strokeOperation_;
  kernel::SessionView view_;
  lwv::RenderSettings settings_;
  kernel::Session session_;
  std::optional<kernel::SessionView> recordedView_;
  bool modified_ = false;
};

}  // namespace lwv::studio
