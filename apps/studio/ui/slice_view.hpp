// One slice view (axial, coronal or sagittal; issue 27 item 6): the slice through the crosshair
// in grey by the window/level, the branch labels over it in their colours, the crosshair's two
// lines in the other views' colours (Slicer's: axial red, sagittal yellow, coronal green).
//
// Mouse, as in Slicer: left-drag adjusts window/level (right: wider, down: brighter); a click, or
// Shift+drag, or moving the mouse with Shift held, puts the crosshair there (the other slices
// follow); the wheel, Up/Down and Page Up/Down move through the slices; right-drag and Ctrl+wheel
// zoom about the mouse, middle-drag pans, R fits the slice again (as in Slicer); ] and [ make the labels'
// overlay more or less opaque (all three views). In Paint mode a left-drag
// paints with the palette's tool on the branches under the brush in this slice: the document's
// tool stroke with its plane (kernel::SlicePlane), its points in the plane's voxel coordinates and
// the brush in voxels — one undo step, recorded in the session, replayed by `lwv apply`.
//
// The image is made on the GUI thread, one pass over the voxels of one slice, only when what it
// shows changed (its slice, the window, the colours or labels), and drawn scaled to the view.
#pragma once

#include <QImage>
#include <QWidget>

#include <functional>

#include "model/slice_geometry.hpp"
#include "model/slice_state.hpp"
#include "model/studio_document.hpp"
#include "ui/render_view.hpp"

namespace lwv::studio {

class SliceView : public QWidget {
  Q_OBJECT

 public:
  SliceView(StudioDocument& document, SliceState& state, SliceAxis axis, QWidget* parent = nullptr);

  SliceAxis axis() const { return axis_; }
  const SliceGeometry& geometry() const { return geometry_; }
  /// The slice shown (the crosshair's coordinate along this view's normal).
  int sliceIndex() const;
  /// The slice's image as drawn (voxel resolution), made now if anything changed since.
  const QImage& sliceImage();
  /// Where the slice's image lies in the widget (aspect kept: the voxels' spacing), zoomed and
  /// panned.
  QRectF imageRect() const;
  /// Zooms by `factor` about a widget position (the voxel under it stays there), 1/4 to 64 times
  /// the fitted size; resetZoom fits the slice to the view again.
  void zoomAbout(const QPointF& anchor, double factor);
  void resetZoom();
  double zoom() const { return zoom_; }
  /// The widget position of a voxel's centre, and the voxel under a widget position (nullopt
  /// outside the slice).
  QPointF positionOf(const std::array<int, 3>& voxel) const;
  std::optional<std::array<int, 3>> voxelAt(const QPointF& position) const;
  /// A widget position in the slice's plane coordinates (kernel::SlicePlane: the two in-plane
  /// index axes in increasing order, voxel centres at integers); nullopt outside the slice.
  std::optional<lwv::PixelPoint> planePoint(const QPointF& position) const;
  /// The widget position of plane coordinates (the inverse of planePoint).
  QPointF positionOfPlanePoint(const lwv::PixelPoint& point) const;
  /// The palette's brush (screen pixels) in voxels of this view: 1 to 200, as a session's brush.
  int brushVoxels(int brushPixels) const;

  void setMode(EditMode mode);
  /// The keys and mouse moves of a slice view: for Help ▸ Keyboard shortcuts.
  static std::vector<std::pair<QString, QString>> viewKeys();
  /// The tool operation a paint stroke starts (as RenderView's).
  void setToolOperation(std::function<kernel::ToolOperation()> provider) { toolOperation_ = std::move(provider); }

 signals:
  void message(const QString& text);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  enum class Drag { None, Pending, WindowLevel, Crosshair, Paint, Pan, Zoom };
  /// The slice fitted to the widget, before zoom and pan.
  QRectF fittedRect() const;
  void invalidate();
  void updateGeometry();
  void moveCrosshairTo(const QPointF& position);

  StudioDocument& document_;
  SliceState& state_;
  SliceAxis axis_;
  SliceGeometry geometry_;
  QImage image_;
  bool dirty_ = true;
  int imageIndex_ = -1;  // the slice the image shows
  std::vector<OverlayColour> colours_;
  int wheelRemainder_ = 0;  // eighths of a degree not yet a whole notch
  EditMode mode_ = EditMode::Navigate;
  std::function<kernel::ToolOperation()> toolOperation_;
  Drag drag_ = Drag::None;
  QPointF pressed_, cursor_, last_;
  double zoom_ = 1.0;
  QPointF pan_;  // of the image's centre from the fitted one, widget pixels
  WindowLevel pressedWindow_;
  std::vector<QPointF> stroke_;
};

}  // namespace lwv::studio
