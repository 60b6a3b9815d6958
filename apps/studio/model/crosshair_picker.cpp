#include "model/crosshair_picker.hpp"

#include <optional>

#include "model/slice_geometry.hpp"

namespace lwv::studio {

CrosshairPicker::CrosshairPicker(StudioDocument& document, QObject* parent) : QObject(parent), document_(document) {}

CrosshairPicker::~CrosshairPicker() { worker_.reset(); }

void CrosshairPicker::pick(double x, double y) {
  if (!document_.isOpen()) return;
  // The view and settings of the click, copied now: the camera may move before the trace runs.
  worker_->post([this, view = document_.view(), settings = document_.settings(), dims = document_.bundle().volume.dims, x, y] {
    std::optional<std::array<int, 3>> voxel;
    QString error;
    try {
      voxel = voxelUnder(document_.traceView(view, settings, {{x, y}}), dims);
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(this, [this, voxel, error] {
      if (voxel) emit picked(*voxel);
      else emit missed(error);
    }, Qt::QueuedConnection);
  });
}

}  // namespace lwv::studio
