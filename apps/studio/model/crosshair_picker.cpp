#include "model/crosshair_picker.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "model/slice_geometry.hpp"

namespace lwv::studio {

CrosshairPicker::CrosshairPicker(StudioDocument& document, QObject* parent) : QObject(parent), document_(document) {}

CrosshairPicker::~CrosshairPicker() { worker_.reset(); }

void CrosshairPicker::pick(double x, double y) {
  if (!document_.isOpen()) return;
  // The view and settings of the click, copied now: the camera may move before the trace runs.
  // The ray goes through the clicked pixel's centre, as strokes' do. The volume of the click is
  // kept too: a file opened before the trace runs makes the result another volume's, dropped.
  const std::weak_ptr<const kernel::Bundle> clicked = document_.sharedBundle();
  const lwv::PixelPoint centre{std::floor(x) + 0.5, std::floor(y) + 0.5};
  worker_->post([this, view = document_.view(), settings = document_.settings(), dims = document_.bundle().volume.dims,
                 clicked, centre] {
    if (clicked.lock() != document_.sharedBundle()) return;
    std::optional<std::array<int, 3>> voxel;
    QString error;
    try {
      voxel = voxelUnder(document_.traceView(view, settings, {centre}), dims);
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(this, [this, voxel, error, clicked] {
      if (clicked.expired() || clicked.lock() != document_.sharedBundle()) return;  // another volume by now
      if (voxel) emit picked(*voxel);
      else emit missed(error);
    }, Qt::QueuedConnection);
  });
}

}  // namespace lwv::studio
