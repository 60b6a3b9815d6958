#include "cuda_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <lwv/error.hpp>
#include <lwv/memory_budget.hpp>

#include "image_scale.hpp"

namespace lwv::cuda {

std::string CudaRenderer::unavailableReason() const {
  static const std::string reason = deviceUnavailableReason();  // asks the driver once
  return reason;
}

void CudaRenderer::requireDevice() const {
  if (const std::string why = unavailableReason(); !why.empty()) throw lwv::PluginError("cuda renderer: " + why);
}

namespace {

enum class ForcedLayout { None, Float, Compact };

// LWV_CUDA_LAYOUT: "float" or "compact" forces a layout (float32 volumes have no compact form);
// "auto" or unset lets setScene choose.
ForcedLayout forcedLayout() {
  const char* value = std::getenv("LWV_CUDA_LAYOUT");
  const std::string v = value ? value : "";
  if (v.empty() || v == "auto") return ForcedLayout::None;
  if (v == "float") return ForcedLayout::Float;
  if (v == "compact") return ForcedLayout::Compact;
  throw lwv::PluginError("cuda renderer: LWV_CUDA_LAYOUT is '" + v + "', not auto, float or compact");
}

// The float layout's bytes per voxel: on the host its copy (scalars, labels, property); on the
// device the same.
std::uint64_t floatLayoutBytes(const lwv::Scene& scene) {
  return scene.volume.size() * (4 + (scene.labels.data ? 2 : 0) + (scene.property ? 4 : 0));
}

// The normalized floats of a scene's voxels only (no labels): what precomputed gradients are made from.
rendering::SampledVolume floatValuesOf(const lwv::Scene& scene) {
  rendering::SampledVolume s;
  s.dims = scene.volume.dims;
  s.spacing = scene.volume.spacing;
  s.values = rendering::normalizedValuesOf(scene.volume);
  return s;
}

}  // namespace

void CudaRenderer::setScene(const lwv::Scene& scene) {
  requireDevice();
  // What the previous scene made goes first (host and device), so that this one fits where it can.
  scene_ = {};
  volume_ = {};
  valueTable_.clear();
  if (device_) device_->releaseVolume();
  if (!device_) device_ = std::make_unique<DeviceScene>();
  gradientsUploaded_ = gradientsTried_ = false;
  const Layout layout = chooseLayout(scene);
  if (layout == Layout::Compact) {
    const std::uint64_t property = scene.property ? scene.volume.size() * sizeof(float) : 0;  // its float copy
    if (const lwv::MemoryBudget budget = lwv::availableMemory(); !budget.fits(property))
      throw lwv::PluginError("cuda renderer: " + lwv::memoryRefusal("the second property's float copy", property, budget));
    volume_ = rendering::sceneOutline(scene, "cuda");
    valueTable_ = rendering::normalizedTableOf(scene.volume);
    device_->uploadVolume(volume_, {nullptr, scene.volume, &valueTable_, scene.labels.data});
  } else {
    const std::uint64_t need = floatLayoutBytes(scene);
    if (const lwv::MemoryBudget budget = lwv::availableMemory(); !budget.fits(need))
      throw lwv::PluginError("cuda renderer: " + lwv::memoryRefusal("the float layout's copy of the voxels", need, budget));
    volume_ = rendering::sampleScene(scene, "cuda");
    device_->uploadVolume(volume_, {volume_.values.data(), {}, nullptr, volume_.labels.empty() ? nullptr : volume_.labels.data()});
  }
  layout_ = layout;
  scene_ = scene;
  buildOccupancy();
  if (table_.rows) {
    occupancy_.classify(table_);
    device_->uploadOccupancy(occupancy_);
  }
}

CudaRenderer::Layout CudaRenderer::chooseLayout(const lwv::Scene& scene) const {
  // The float layout is the faster (8-bit texels and their value table cost 34–38 % more per frame
  // on an H100 and an H200: docs/cuda-performance.md); the compact one holds 1–2 B per voxel instead of 4
  // and no host copy, and is taken where the float layout does not fit the device or the host.
  const ForcedLayout forced = forcedLayout();
  if (scene.volume.type == lwv::ScalarType::Float32 || forced == ForcedLayout::Float) return Layout::Float;
  if (forced == ForcedLayout::Compact) return Layout::Compact;
  const std::uint64_t bytes = floatLayoutBytes(scene), margin = std::uint64_t{256} << 20;
  const bool fits = lwv::availableMemory().fits(bytes) && bytes + margin <= device_->freeMemory();
  return fits ? Layout::Float : Layout::Compact;
}

void CudaRenderer::buildOccupancy() {
  if (layout_ == Layout::Float) return occupancy_.build(volume_);
  const lwv::BranchId* labels = scene_.labels.data;
  const auto label = [labels](std::size_t i) { return labels ? labels[i] : lwv::BranchId{0}; };
  const float* table = valueTable_.data();
  if (scene_.volume.type == lwv::ScalarType::UInt8) {
    const auto* codes = static_cast<const std::uint8_t*>(scene_.volume.data);
    occupancy_.build(volume_.dims, [codes, table](std::size_t i) { return table[codes[i]]; }, label);
  } else {  // uint16, int16 (indexed by its 16 bits)
    const auto* codes = static_cast<const std::uint16_t*>(scene_.volume.data);
    occupancy_.build(volume_.dims, [codes, table](std::size_t i) { return table[codes[i]]; }, label);
  }
}

void CudaRenderer::updateLabels(const lwv::Scene& scene) {
  // The volume's texture and gradients stay on the device: only the labels travel again.
  requireDevice();
  if (!device_ || !hasScene() || scene.volume.dims != volume_.dims || !scene.labels.data || !scene_.labels.data)
    return setScene(scene);
  if (layout_ == Layout::Compact) {  // no copy to compare with: every brick's branches listed again
    try {
      device_->uploadLabels(scene.labels.data, scene.labels.size());
    } catch (...) {
      scene_ = {};  // host and device differ now: the next scene goes whole (setScene)
      throw;
    }
    scene_ = scene;
    buildOccupancy();
  } else {
    if (!rendering::takeLabels(volume_, occupancy_, scene.labels)) return setScene(scene);
    try {
      device_->uploadLabels(volume_.labels.data(), volume_.labels.size());
    } catch (...) {
      scene_ = {};
      throw;
    }
    scene_ = scene;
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
  uploadGradientsIfWanted();
  if (correctionChanged && table_.rows) {
    prepareCorrection();
    device_->uploadTables(table_, {}, true);
  }
}

void CudaRenderer::uploadGradientsIfWanted() {
  const lwv::RenderSettings& s = frame_.settings;
  const bool wanted = s.gradientMode == lwv::GradientMode::Precomputed && s.shading;
  if (!wanted || gradientsTried_ || !hasScene()) return;
  gradientsTried_ = true;  // once per scene: where they do not fit, they will not fit at the next view either
  // Host: the gradients (12 B per voxel), packed for the device (16 B) and, in the compact layout,
  // the floats they are made from (4 B). Where they do not fit, here or on the device, shading
  // takes them on the fly, as the CPU renderer does; --stats says which.
  const std::uint64_t n = scene_.volume.size();
  if (!lwv::availableMemory().fits(n * (12 + 16 + (layout_ == Layout::Compact ? 4 : 0)))) return;
  gradientsUploaded_ =
      device_->uploadGradients(rendering::precomputeGradients(layout_ == Layout::Float ? volume_ : floatValuesOf(scene_)));
}

lwv::Image CudaRenderer::render(lwv::RenderStats* stats) {
  // (a failed setScene or updateLabels has freed the previous scene: no frame of stale state)
  if (!device_ || !hasScene() || table_.rows == 0) throw lwv::PluginError("cuda renderer: no scene or no transfer functions");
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
  s.voxelLayout = layout_ == Layout::Compact ? "compact" : "float";
  const bool precomputed = gradientsUploaded_ && frame_.settings.shading && frame_.settings.gradientMode == lwv::GradientMode::Precomputed;
  s.gradients = precomputed ? "precomputed" : "on the fly";
  s.voxelBytes = device_->voxelBytes();
  if (stats) *stats = s;
  return image;
}

std::vector<lwv::RayTrace> CudaRenderer::trace(const std::vector<lwv::PixelPoint>& pixels) {
  if (!device_ || !hasScene() || table_.rows == 0) throw lwv::PluginError("cuda renderer: no scene to trace");
  return device_->trace(frame_, pixels);
}

}  // namespace lwv::cuda
