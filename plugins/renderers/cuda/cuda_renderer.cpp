#include "cuda_renderer.hpp"

#include <algorithm>
#include <cmath>

#include <lwv/error.hpp>

#include "image_scale.hpp"

namespace lwv::cuda {

std::string CudaRenderer::unavailableReason() const {
  static const std::string reason = deviceUnavailableReason();  // asks the driver once
  return reason;
}

void CudaRenderer::requireDevice() const {
  if (const std::string why = unavailableReason(); !why.empty()) throw lwv::PluginError("cuda renderer: " + why);
}

void CudaRenderer::setScene(const lwv::Scene& scene) {
  requireDevice();
  rendering::SampledVolume s = rendering::sampleScene(scene, "cuda");
  if (!device_) device_ = std::make_unique<DeviceScene>();
  device_->uploadVolume(s);
  volume_ = std::move(s);
  gradientsUploaded_ = false;
  occupancy_.build(volume_);
  if (table_.rows) {
    occupancy_.classify(table_);
    device_->uploadOccupancy(occupancy_);
  }
}

void CudaRenderer::updateLabels(const lwv::Scene& scene) {
  // The volume's texture and gradients stay on the device: only the labels travel again.
  requireDevice();
  if (!device_ || volume_.values.empty() || scene.volume.dims != volume_.dims ||
      !rendering::takeLabels(volume_, occupancy_, scene.labels))
    return setScene(scene);
  try {
    device_->uploadLabels(volume_);
  } catch (...) {
    volume_.values.clear();  // host and device differ now: the next scene goes whole (setScene)
    throw;
  }
  if (table_.rows) {
    occupancy_.classify(table_);
    device_->uploadOccupancy(occupancy_);
  }
}

void CudaRenderer::updateTransferFunctions(const lwv::TransferFunctionTable& table,
                                           const std::vector<lwv::BranchId>& changedRows) {
  requireDevice();
  if (!device_) throw lwv::PluginError("cuda renderer: no scene");
  if (table.rows() == 0) throw lwv::PluginError("cuda renderer: the transfer-function table has no rows");
  const bool reshape = table_.update(table, changedRows);
  prepareCorrection();
  device_->uploadTables(table_, reshape ? std::vector<lwv::BranchId>{} : changedRows, reshape);
  occupancy_.classify(table_);
  device_->uploadOccupancy(occupancy_);
}

void CudaRenderer::updateTransferFunction2D(const lwv::TransferFunction2D& function) {
  requireDevice();
  if (!device_) throw lwv::PluginError("cuda renderer: no scene");
  if (!function.empty() && volume_.property.empty())
    throw lwv::PluginError("cuda renderer: the scene has no second property for 2-D transfer functions");
  table_.setWidgets(function);
  device_->uploadWidgets(table_);
  if (table_.rows) {
    occupancy_.classify(table_);
    device_->uploadOccupancy(occupancy_);
  }
}

void CudaRenderer::updateLitSpheres(const std::vector<lwv::Image>& maps, const std::vector<std::int32_t>& styleOfRow) {
  requireDevice();
  if (!device_) throw lwv::PluginError("cuda renderer: no scene");
  for (const auto& m : maps)
    if (m.width != maps.front().width) throw lwv::PluginError("cuda renderer: sphere maps must all have one size");
  table_.setLitSpheres(maps, styleOfRow);
  device_->uploadLitSpheres(table_);
}

void CudaRenderer::prepareCorrection() {
  if (frame_.settings.referenceQuality || table_.rows == 0) {
    table_.corrected.clear();
    return;
  }
  table_.prepareCorrection(frame_.settings.step);  // exponent: step in voxels of the smallest spacing
}

void CudaRenderer::setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings) {
  if (viewport.width == 0 || viewport.height == 0) throw lwv::PluginError("cuda renderer: empty viewport");
  if (!(settings.step > 0.0) || !std::isfinite(settings.step)) throw lwv::PluginError("cuda renderer: step must be positive");
  const bool correctionChanged = settings.step != frame_.settings.step || settings.referenceQuality != frame_.settings.referenceQuality;
  frame_ = {camera, viewport, settings};
  if (!device_) return;
  const bool wantGradients = settings.gradientMode == lwv::GradientMode::Precomputed && settings.shading;
  if (wantGradients && !gradientsUploaded_) {
    device_->uploadGradients(rendering::precomputeGradients(volume_));
    gradientsUploaded_ = true;
  }
  if (correctionChanged && table_.rows) {
    prepareCorrection();
    device_->uploadTables(table_, {}, true);
  }
}

lwv::Image CudaRenderer::render(lwv::RenderStats* stats) {
  if (!device_ || table_.rows == 0) throw lwv::PluginError("cuda renderer: no scene or no transfer functions");
  FrameSettings frame = frame_;
  frame.viewport = rendering::scaledViewport(frame_.viewport, frame_.settings);
  lwv::RenderStats s;
  double kernelMs = 0;
  lwv::Image image = device_->render(frame, s.samples, kernelMs);
  if (frame.viewport.width != frame_.viewport.width || frame.viewport.height != frame_.viewport.height)
    image = rendering::upscale(image, frame_.viewport);
  s.rays = std::uint64_t{frame.viewport.width} * frame.viewport.height;
  s.milliseconds = kernelMs;  // CUDA events around the kernel
  s.tableRowsUploaded = device_->takeRowsUploaded();
  if (stats) *stats = s;
  return image;
}

std::vector<lwv::RayTrace> CudaRenderer::trace(const std::vector<lwv::PixelPoint>& pixels) {
  if (!device_ || table_.rows == 0) throw lwv::PluginError("cuda renderer: no scene to trace");
  return device_->trace(frame_, pixels);
}

}  // namespace lwv::cuda
