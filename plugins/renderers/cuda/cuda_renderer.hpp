// The CUDA renderer: the CPU reference's images at GPU speed. Host-side state (styled tables,
// occupancy grid, precomputed gradients) is the CPU renderer's own code (renderers/common), and so
// is the marching: the kernels (render_kernels.cu) call the host-and-device functions of
// renderers/common/march/ that the CPU ray marcher calls; device_resources.cu holds what the GPU
// keeps (device_params.hpp is what a launch receives). Nothing touches CUDA until setScene(), so the plugin loads
// and reports its availability on machines without a GPU.
//
// Layouts (issue 28): the float layout holds normalized floats on the device (4 B per voxel) and
// a copy on the host; the compact layout holds an 8- or 16-bit volume's own codes on the device
// (1–2 B) and reads the scene's arrays in place on the host. The float layout is the faster and is
// chosen where it fits the device and the host; else the compact one. LWV_CUDA_LAYOUT=float or
// compact forces one (auto or unset: the choice); --stats reports it.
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
  enum class Layout { Float, Compact };
  Layout chooseLayout(const lwv::Scene& scene) const;
  void requireDevice() const;
  void prepareCorrection();
  void buildOccupancy();
  void uploadGradientsIfWanted();
  bool hasScene() const { return scene_.volume.data != nullptr; }

  Layout layout_ = Layout::Float;
  lwv::Scene scene_;                // its views stay valid until the next setScene (the SDK's contract)
  std::vector<float> valueTable_;   // the compact layout: normalized value per code
  rendering::SampledVolume volume_;  // the float layout's copy; the compact layout's outline only
  rendering::TableCopy table_;
  rendering::OccupancyGrid occupancy_;
  std::unique_ptr<DeviceScene> device_;
  FrameSettings frame_;
  bool gradientsUploaded_ = false;
  bool gradientsTried_ = false;  // precomputed gradients asked for this scene (uploaded or not)
};

}  // namespace lwv::cuda
