// The CPU reference renderer: front-to-back emission–absorption raycasting with local transfer
// functions, in float (interactive) or double (reference) precision.
#pragma once

#include <lwv/renderer.hpp>

#include "cell_maxima.hpp"
#include "occupancy_grid.hpp"
#include "packed_voxels.hpp"
#include "step_table.hpp"
#include "transfer_table.hpp"
#include "volume_sampler.hpp"
#include "voxel_layout.hpp"
#include "voxel_values.hpp"

namespace lwv::cpu {

using namespace lwv::rendering;  // the host code shared with the CUDA renderer

class CpuRenderer : public lwv::Renderer {
 public:
  std::string unavailableReason() const override { return {}; }
  void setScene(const lwv::Scene& scene) override;
  void updateLabels(const lwv::Scene& scene) override;
  void updateTransferFunctions(const lwv::TransferFunctionTable& table,
                               const std::vector<lwv::BranchId>& changedRows) override;
  void setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings) override;
  lwv::Image render(lwv::RenderStats* stats) override;
  std::vector<lwv::RayTrace> trace(const std::vector<lwv::PixelPoint>& pixels) override;
  void updateTransferFunction2D(const lwv::TransferFunction2D& function) override;
  void updateLitSpheres(const std::vector<lwv::Image>& maps, const std::vector<std::int32_t>& styleOfRow) override;
  void setCancelFlag(const std::atomic<bool>* cancel) override { cancel_ = cancel; }

 private:
  template <typename Real, typename Values>
  lwv::Image renderAt(const Values& values, const lwv::Viewport& viewport, lwv::RenderStats& stats) const;
  template <typename Real, typename Values>
  std::vector<lwv::RayTrace> traceAt(const Values& values, const std::vector<lwv::PixelPoint>& pixels) const;
  /// Calls f with the reader of the scalars the layout holds (voxel_values.hpp).
  template <typename F>
  decltype(auto) withValues(F&& f) const;
  const lwv::BranchId* labels() const;
  bool hasScene() const { return scene_.data != nullptr; }
  std::uint64_t voxelBytes() const;
  unsigned threadCount() const;
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  void prepareCorrection();
  void prepareGradients();
  void buildSkipping();

  VoxelLayout layout_ = VoxelLayout::Float;
  lwv::VolumeView scene_;                   // the scene's voxels (the compact layout reads them in place)
  const lwv::BranchId* sceneLabels_ = nullptr;  // the scene's labels, likewise, or null
  std::vector<float> valueTable_;           // compact, 8- or 16-bit voxels: their normalized values
  SampledVolume volume_;  // the grid; in the float layout the scalars and labels too
  PackedVoxels packed_;  // scalars with precomputed gradients (float marching), or empty
  TableCopy table_;
  CellMaxima maxima_;  // per cell, its largest scalar (the finest empty-space skipping)
  StepTable steps_;  // the tables with step-corrected opacities (float marching), or empty
  OccupancyGrid occupancy_;
  lwv::Camera camera_;
  lwv::Viewport viewport_;
  lwv::RenderSettings settings_;
  const std::atomic<bool>* cancel_ = nullptr;  // render() stops at the next tile once it reads true
};

}  // namespace lwv::cpu
