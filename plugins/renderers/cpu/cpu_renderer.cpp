#include "cpu_renderer.hpp"

#include <atomic>
#include <chrono>
#include <thread>

#include <lwv/error.hpp>

#include "image_scale.hpp"
#include "parallel_slabs.hpp"
#include "ray_marcher.hpp"

namespace lwv::cpu {

namespace {

MarchConfig configOf(const lwv::RenderSettings& s, const lwv::Camera& camera) {
  MarchConfig c;
  c.view = lwv::basisOf(camera);
  c.step = s.step;
  c.shading = s.shading;
  c.labelMode = s.labelMode;
  c.earlyTermination = s.referenceQuality ? 2.0 : s.earlyTermination;
  c.skipping = s.emptySpaceSkipping && !s.referenceQuality;
  return c;
}

SceneShape shapeOf(const lwv::Scene& scene) {
  return {scene.volume.size(), scene.volume.type, scene.labels.data != nullptr, scene.property != nullptr};
}

}  // namespace

template <typename F>
decltype(auto) CpuRenderer::withValues(F&& f) const {
  if (layout_ == VoxelLayout::Float) return f(FloatCopy{volume_.values.data()});
  switch (scene_.type) {
    case lwv::ScalarType::UInt8: return f(LookupValues<std::uint8_t>{static_cast<const std::uint8_t*>(scene_.data), valueTable_.data()});
    case lwv::ScalarType::UInt16:
    case lwv::ScalarType::Int16: return f(LookupValues<std::uint16_t>{static_cast<const std::uint16_t*>(scene_.data), valueTable_.data()});
    case lwv::ScalarType::Float32: break;
  }
  return f(InPlaceFloats{scene_});
}

void CpuRenderer::setScene(const lwv::Scene& scene) {
  // What the previous scene made goes first: the new one is measured against the memory without it.
  volume_ = {};
  packed_.clear();
  maxima_ = {};
  valueTable_.clear();
  scene_ = {};
  sceneLabels_ = nullptr;
  layout_ = chooseLayout(shapeOf(scene), lwv::availableMemory());
  volume_ = layout_ == VoxelLayout::Float ? rendering::sampleScene(scene, "cpu") : rendering::sceneOutline(scene, "cpu");
  scene_ = scene.volume;
  sceneLabels_ = scene.labels.data;
  if (layout_ == VoxelLayout::Compact) valueTable_ = rendering::normalizedTableOf(scene_);
  prepareGradients();
  withValues([&](const auto& values) { maxima_.build(volume_.dims, values); });
  buildSkipping();
}

void CpuRenderer::buildSkipping() {
  withValues([&](const auto& values) {
    const lwv::BranchId* l = labels();
    occupancy_.build(volume_.dims, [&](std::size_t i) { return values[i]; },
                     [l](std::size_t i) { return l ? l[i] : lwv::BranchId{0}; });
  });
  if (table_.rows) occupancy_.classify(table_);
}

const lwv::BranchId* CpuRenderer::labels() const {
  if (layout_ == VoxelLayout::Compact) return sceneLabels_;
  return volume_.labels.empty() ? nullptr : volume_.labels.data();
}

std::uint64_t CpuRenderer::voxelBytes() const {
  const auto bytes = [](const auto& v) { return static_cast<std::uint64_t>(v.size() * sizeof(v[0])); };
  return bytes(volume_.values) + bytes(volume_.labels) + bytes(volume_.gradients) + bytes(volume_.property) +
         bytes(valueTable_) + packed_.bytes() + maxima_.bytes();
}

void CpuRenderer::updateLabels(const lwv::Scene& scene) {
  // The values, gradients and cell maxima stay: only the labels and the bricks' branch lists change.
  if (!hasScene() || scene.volume.dims != volume_.dims) return setScene(scene);
  if (layout_ == VoxelLayout::Compact) {  // no copy to compare with: every brick's branches listed again
    if (!scene.labels.data || !sceneLabels_) return setScene(scene);
    scene_ = scene.volume;
    sceneLabels_ = scene.labels.data;
    return buildSkipping();
  }
  if (!rendering::takeLabels(volume_, occupancy_, scene.labels)) return setScene(scene);
  if (table_.rows) occupancy_.classify(table_);
}

void CpuRenderer::updateTransferFunction2D(const lwv::TransferFunction2D& function) {
  if (!function.empty() && volume_.property.empty())
    throw lwv::PluginError("cpu renderer: the scene has no second property for 2-D transfer functions");
  table_.setWidgets(function);
  occupancy_.classify(table_);
}

void CpuRenderer::updateLitSpheres(const std::vector<lwv::Image>& maps, const std::vector<std::int32_t>& styleOfRow) {
  table_.setLitSpheres(maps, styleOfRow);
}

void CpuRenderer::updateTransferFunctions(const lwv::TransferFunctionTable& table,
                                          const std::vector<lwv::BranchId>& changedRows) {
  if (table.rows() == 0) throw lwv::PluginError("cpu renderer: the transfer-function table has no rows");
  table_.update(table, changedRows);
  occupancy_.classify(table_);
  prepareCorrection();
}

void CpuRenderer::prepareCorrection() {
  const double voxel = std::min({volume_.spacing[0], volume_.spacing[1], volume_.spacing[2]});
  if (settings_.referenceQuality || table_.rows == 0) {
    table_.corrected.clear();  // reference: the exact pow for every sample
    steps_.build(table_);
    return;
  }
  const double delta = settings_.step * voxel;
  table_.prepareCorrection(delta / voxel);
  steps_.build(table_);
}

void CpuRenderer::setView(const lwv::Camera& camera, const lwv::Viewport& viewport, const lwv::RenderSettings& settings) {
  if (viewport.width == 0 || viewport.height == 0) throw lwv::PluginError("cpu renderer: empty viewport");
  if (!(settings.step > 0.0) || !std::isfinite(settings.step)) throw lwv::PluginError("cpu renderer: step must be positive");
  camera_ = camera;
  viewport_ = viewport;
  settings_ = settings;
  prepareGradients();
  prepareCorrection();
}

void CpuRenderer::prepareGradients() {
  // Precomputed gradients live with the scalars, quantized (8 B per voxel), for float marching,
  // and as floats of their own (12 B per voxel) for the double-precision reference; only the form
  // in use is kept. The compact layout, and the float layout where they do not fit in the memory
  // available, take gradients on the fly (issue 28).
  const bool asked = settings_.gradientMode == lwv::GradientMode::Precomputed && settings_.shading && hasScene() &&
                     layout_ == VoxelLayout::Float;
  const bool reference = settings_.referenceQuality;
  const bool held = reference ? !volume_.gradients.empty() : !packed_.empty();
  const bool precomputed =
      asked && (held || lwv::availableMemory().fits(precomputedGradientBytes(volume_.values.size(), reference)));
  const bool packed = precomputed && !reference;
  if (packed && packed_.empty()) packed_.build(volume_);
  if (!packed) packed_.clear();
  if (precomputed && !packed && volume_.gradients.empty()) volume_.gradients = precomputeGradients(volume_);
  if (packed || !precomputed) std::vector<float>().swap(volume_.gradients);
}

unsigned CpuRenderer::threadCount() const {
  return rendering::workerCount(settings_.threads);
}

template <typename Real, typename Values>
lwv::Image CpuRenderer::renderAt(const Values& values, const lwv::Viewport& vp, lwv::RenderStats& stats) const {
  lwv::Image image(vp.width, vp.height);
  MarchConfig config = configOf(settings_, camera_);
  config.labelTransparent = false;  // an image needs no branch of a transparent sample
  const RayMarcher<Real, Values> marcher(volume_, values, labels(), &packed_, &steps_, &maxima_, table_, occupancy_, config);
  const auto& bg = settings_.background;
  const lwv::RayGenerator rays(camera_, vp);
  // Tiles of 16×16 pixels: neighbouring rays read the same voxels while they are in cache.
  constexpr std::uint32_t kTile = 16;
  constexpr std::uint32_t kTogether = 2;  // rays marched together (RayMarcher::marchTogether)
  const std::uint32_t tilesX = (vp.width + kTile - 1) / kTile, tiles = tilesX * ((vp.height + kTile - 1) / kTile);
  std::atomic<std::uint32_t> nextTile{0};
  std::atomic<std::uint64_t> totalSamples{0};
  const auto composite = [&](const Rgba4<Real>& c, std::uint32_t x, std::uint32_t y) {  // over the background
    const Real rest = (1 - c.a) * static_cast<Real>(bg[3]);
    float* out = image.pixel(x, y);
    out[0] = static_cast<float>(std::clamp<Real>(c.r + rest * static_cast<Real>(bg[0]), 0, 1));
    out[1] = static_cast<float>(std::clamp<Real>(c.g + rest * static_cast<Real>(bg[1]), 0, 1));
    out[2] = static_cast<float>(std::clamp<Real>(c.b + rest * static_cast<Real>(bg[2]), 0, 1));
    out[3] = static_cast<float>(std::clamp<Real>(c.a + rest, 0, 1));
  };
  auto work = [&] {
    std::uint64_t samples = 0;
    for (std::uint32_t tile; (tile = nextTile++) < tiles;) {
      if (cancelled()) break;  // a newer frame was asked for: this one is dropped
      const std::uint32_t x0 = (tile % tilesX) * kTile, y0 = (tile / tilesX) * kTile;
      for (std::uint32_t y = y0; y < std::min(y0 + kTile, vp.height); ++y) {
        const std::uint32_t x1 = std::min(x0 + kTile, vp.width);
        std::uint32_t x = x0;
        for (; x + kTogether <= x1; x += kTogether) {  // neighbouring rays at once
          lwv::Ray group[kTogether];
          Rgba4<Real> colours[kTogether];
          for (std::uint32_t i = 0; i < kTogether; ++i) group[i] = rays(x + i + 0.5, y + 0.5);
          marcher.template marchTogether<kTogether>(group, samples, colours);
          for (std::uint32_t i = 0; i < kTogether; ++i) composite(colours[i], x + i, y);
        }
        for (; x < x1; ++x) composite(marcher.march(rays(x + 0.5, y + 0.5), samples, [](const MarchSample<Real>&) {}), x, y);
      }
    }
    totalSamples += samples;
  };
  rendering::onWorkers(threadCount(), work);
  if (cancelled()) return {};
  stats.rays = std::uint64_t{vp.width} * vp.height;
  stats.samples = totalSamples;
  return image;
}

lwv::Image CpuRenderer::render(lwv::RenderStats* stats) {
  if (!hasScene()) throw lwv::PluginError("cpu renderer: no scene");
  if (table_.rows == 0) throw lwv::PluginError("cpu renderer: no transfer functions");
  const auto start = std::chrono::steady_clock::now();
  lwv::RenderStats s;
  const lwv::Viewport vp = scaledViewport(viewport_, settings_);
  lwv::Image image = withValues([&](const auto& values) {
    return settings_.referenceQuality ? renderAt<double>(values, vp, s) : renderAt<float>(values, vp, s);
  });
  if (image.width == 0) return {};  // cancelled
  if (vp.width != viewport_.width || vp.height != viewport_.height) image = upscale(image, viewport_);
  s.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  s.voxelLayout = nameOf(layout_);
  s.gradients = packed_.empty() && volume_.gradients.empty() ? "on the fly" : "precomputed";
  s.voxelBytes = voxelBytes();
  if (stats) *stats = s;
  return image;
}

template <typename Real, typename Values>
std::vector<lwv::RayTrace> CpuRenderer::traceAt(const Values& values, const std::vector<lwv::PixelPoint>& pixels) const {
  std::vector<lwv::RayTrace> traces(pixels.size());
  MarchConfig config = configOf(settings_, camera_);
  config.colour = false;  // a trace reports opacities and visibility: no colour is composited
  const RayMarcher<Real, Values> marcher(volume_, values, labels(), &packed_, &steps_, &maxima_, table_, occupancy_, config);
  const lwv::RayGenerator rays(camera_, viewport_);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    std::uint64_t samples = 0;
    for (std::size_t i; (i = next++) < pixels.size();) {
      traces[i].pixel = pixels[i];
      marcher.march(rays(pixels[i].x, pixels[i].y), samples, [&](const MarchSample<Real>& s) {
        traces[i].samples.push_back({static_cast<float>(s.scalar), static_cast<float>(s.opacity),
                                     static_cast<float>(s.visibility), static_cast<float>(s.depth), s.branch,
                                     {static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.z)}});
      });
    }
  };
  // Each ray's samples are its own: the result is independent of threads.
  rendering::onWorkers(static_cast<unsigned>(std::min<std::size_t>(threadCount(), std::max<std::size_t>(pixels.size(), 1))), work);
  return traces;
}

std::vector<lwv::RayTrace> CpuRenderer::trace(const std::vector<lwv::PixelPoint>& pixels) {
  if (!hasScene() || table_.rows == 0) throw lwv::PluginError("cpu renderer: no scene to trace");
  return withValues([&](const auto& values) {
    return settings_.referenceQuality ? traceAt<double>(values, pixels) : traceAt<float>(values, pixels);
  });
}

}  // namespace lwv::cpu
