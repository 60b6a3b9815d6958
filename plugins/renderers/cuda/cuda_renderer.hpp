// The CUDA renderer: the CPU reference's images at GPU speed. Host-side state (styled tables,
// occupancy grid, precomputed gradients) is the CPU renderer's own code (renderers/common); the
// device does the per-pixel marching. Nothing touches CUDA until setScene(), so the plugin loads
// and reports its availability on machines without a GPU.
#pragma once

#include <memory>

#include <lwv/renderer.hpp>

#include "device_scene.hpp"

namespace lwv::cuda {

class CudaRenderer : public lwv::Renderer {
 public:
  std::string unavailableReason() const override;
  void setScene(const lwv::Scene& scene) override;
  void updateLabels(const lwv::Scene& scene) override;
  void updateTransferFunctions(const lwv::TransferFunctionTable& table,
                               const std::vector<lwv::BranchId>& changedRows) override;
  void setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings) override;
  lwv::Image render(lwv::RenderStats* stats) override;
  std::vector<lwv::RayTrace> trace(const std::vector<lwv::PixelPoint>& pixels) override;
  void updateTransferFunction2D(const lwv::TransferFunction2D& function) override;
  void updateLitSpheres(const std::vector<lwv::Image>& maps, const std::vector<std::int32_t>& styleOfRow) override;

 private:
  void requireDevice() const;
  void prepareCorrection();

  rendering::SampledVolume volume_;
  rendering::TableCopy table_;
  rendering::OccupancyGrid occupancy_;
  std::unique_ptr<DeviceScene> device_;
  FrameSettings frame_;
  bool gradientsUploaded_ = false;
};

}  // namespace lwv::cuda
