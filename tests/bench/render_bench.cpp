// Renderer speed for the CUDA issue's figures: 800×600, step 0.5 voxel, full shading, on real
// volumes (bundles made in process) and on a synthetic N³ volume, for every available renderer
// in one run; median of ≥ 100 frames after warm-up (the renderers time their frames — the CUDA
// renderer with CUDA events), ray traversal for a 200-pixel stroke, and the memory-bandwidth floor
// (bytes that must be read once / 3.35 TB/s, the H100 SXM's HBM3 bandwidth).
//
// Usage: lwv_render_bench [--frames N] [--cpu-frames N] [--synthetic N] [--synthetic-labels K]
//                         [--viewport W H] [--synthetic-only]
// --synthetic-labels K gives the synthetic volume K branches (bands of its values), so that labels
// are read as on a preprocessed scan (issue 28: 2048³ of uint8 plus labels on one H100); the
// layout the renderer chose and its device bytes per voxel are reported (LWV_CUDA_LAYOUT=float
// forces the float layout for comparison).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "core/io/volume_reader.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/transfer_function_spec.hpp"

namespace {

constexpr double kBandwidth = 3.35e12;  // bytes/s

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double medianMs = 0, minMs = 0;
  std::uint64_t samples = 0;
  lwv::RenderStats last;
};

Timing timeFrames(lwv::Renderer& r, int warmup, int frames) {
  lwv::RenderStats s;
  for (int i = 0; i < warmup; ++i) r.render(&s);
  std::vector<double> ms;
  for (int i = 0; i < frames; ++i) {
    r.render(&s);
    ms.push_back(s.milliseconds);
  }
  return {median(ms), *std::min_element(ms.begin(), ms.end()), s.samples, s};
}

double timeTrace(lwv::Renderer& r, int repeats) {
  std::vector<lwv::PixelPoint> stroke;
  for (int i = 0; i < 200; ++i) stroke.push_back({250.5 + 1.5 * i, 220.5 + 0.8 * i});  // a 200-pixel stroke
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const auto traces = r.trace(stroke);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (traces.size() != stroke.size()) throw std::runtime_error("trace returned the wrong number of rays");
  }
  return median(ms);
}

lwv::kernel::Volume synthetic(std::uint32_t n) {
  // Marschner–Lobb-like field (f_M = 6, α = 0.25), normalized to uint8: real structure everywhere.
  // The field is a sum of a term in z and a term in (x, y), each computed once per row or slice,
  // and the slices are filled on every core: a 2048³ volume is made in seconds, not minutes.
  lwv::kernel::Volume v;
  v.dims = {n, n, n};
  v.type = lwv::ScalarType::UInt8;
  v.bytes.resize(std::size_t{n} * n * n);
  const double pi = 3.14159265358979323846;
  const auto coordinate = [n](std::uint32_t i) { return 2.0 * i / (n - 1) - 1; };
  std::vector<double> radial(std::size_t{n} * n);
  for (std::uint32_t y = 0; y < n; ++y)
    for (std::uint32_t x = 0; x < n; ++x) {
      const double r = std::hypot(coordinate(x), coordinate(y));
      radial[x + std::size_t{n} * y] = 0.25 * (1 + std::cos(2 * pi * 6 * std::cos(pi * r / 2)));
    }
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < threads; ++t)
    workers.emplace_back([&, t] {
      for (std::uint32_t z = t; z < n; z += threads) {
        const double axial = 1 - std::sin(pi * coordinate(z) / 2);
        auto* slice = reinterpret_cast<std::uint8_t*>(v.bytes.data()) + std::size_t{n} * n * z;
        for (std::size_t i = 0; i < radial.size(); ++i)
          slice[i] = static_cast<std::uint8_t>(std::clamp((axial + radial[i]) / 2.5, 0.0, 1.0) * 255);
      }
    });
  for (auto& w : workers) w.join();
  lwv::kernel::finalizeVolume(v, lwv::kernel::NonFinitePolicy::Replace, "synthetic");
  return v;
}

// K branches as bands of equal width of the values (labels as a preprocessed scan has them).
std::vector<lwv::BranchId> bandLabels(const lwv::kernel::Volume& v, unsigned k) {
  std::vector<lwv::BranchId> labels(v.size());
  const auto* codes = reinterpret_cast<const std::uint8_t*>(v.bytes.data());
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<lwv::BranchId>(codes[i] * k / 256);
  return labels;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 100, cpuFrames = 3;
  std::uint32_t syntheticSize = 1024, viewWidth = 800, viewHeight = 600;
  unsigned syntheticLabels = 0;
  bool syntheticOnly = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) frames = std::stoi(argv[++i]);
    else if (a == "--cpu-frames" && i + 1 < argc) cpuFrames = std::stoi(argv[++i]);
    else if (a == "--synthetic" && i + 1 < argc) syntheticSize = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    else if (a == "--synthetic-labels" && i + 1 < argc) syntheticLabels = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (a == "--synthetic-only") syntheticOnly = true;
    else if (a == "--viewport" && i + 2 < argc) {
      viewWidth = static_cast<std::uint32_t>(std::stoul(argv[++i]));
      viewHeight = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    } else {
      std::cerr << "lwv_render_bench: unknown or incomplete option " << a << "\n";
      return 2;
    }
  }
  lwv::kernel::PluginHost host;
  host.loadFrom({LWV_BUILD_PLUGIN_DIR});
  std::vector<std::shared_ptr<lwv::Renderer>> renderers;
  std::vector<std::string> names;
  for (const auto& name : host.names(lwv::PluginKind::Renderer)) {
    auto r = host.create<lwv::PluginKind::Renderer>(name);
    if (!r->unavailableReason().empty()) {
      std::cerr << "skipping renderer " << name << ": " << r->unavailableReason() << "\n";
      continue;
    }
    renderers.push_back(r);
    names.push_back(name);
  }
  lwv::RenderSettings settings;  // step 0.5, shading, ERT 0.99, skipping, nearest labels
  settings.gradientMode = lwv::GradientMode::Precomputed;
  if (syntheticSize < 2 || syntheticLabels > 256 || viewWidth == 0 || viewHeight == 0) {
    std::cerr << "lwv_render_bench: --synthetic ≥ 2, --synthetic-labels ≤ 256, a viewport of at least 1×1\n";
    return 2;
  }
  const lwv::Viewport viewport{viewWidth, viewHeight};
  nlohmann::json results = nlohmann::json::array();

  auto run = [&](const std::string& label, const lwv::kernel::Volume& volume, const std::vector<lwv::BranchId>* labels,
                 std::size_t rows, const lwv::RenderSettings& settings) {
    lwv::Scene scene;
    scene.volume = volume.view();
    if (labels) scene.labels = {volume.dims, labels->data()};
    const auto table = lwv::kernel::tableFrom(lwv::kernel::defaultTransferFunction(volume.view()), rows);
    const auto camera = lwv::framingCamera(volume.dims, volume.spacing, 30, 20, 1, false);
    // Bytes a frame must read at least once: the scalars as the compact layout holds them (their
    // own codes) and labels; each renderer's entry gives the floor of the bytes it reports.
    const double bytes = static_cast<double>(volume.size()) * (lwv::bytesPerVoxel(volume.type) + (labels ? 2.0 : 0.0));
    nlohmann::json entry{{"volume", label}, {"dims", volume.dims}, {"floor_ms", 1e3 * bytes / kBandwidth},
                         {"gradients", settings.gradientMode == lwv::GradientMode::Precomputed ? "precomputed" : "on the fly"}};
    for (std::size_t k = 0; k < renderers.size(); ++k) {
      auto& r = *renderers[k];
      r.setScene(scene);
      r.setView(camera, viewport, settings);
      r.updateTransferFunctions(table, {});
      const bool gpu = names[k] != "cpu";
      const Timing t = timeFrames(r, gpu ? 10 : 1, gpu ? frames : cpuFrames);
      entry[names[k]] = {{"median_ms", t.medianMs}, {"min_ms", t.minMs}, {"samples", t.samples},
                         {"frames", gpu ? frames : cpuFrames}, {"trace_200px_ms", timeTrace(r, gpu ? 100 : 3)},
                         {"layout", t.last.voxelLayout}, {"gradients", t.last.gradients},
                         {"voxel_bytes_per_voxel", static_cast<double>(t.last.voxelBytes) / static_cast<double>(volume.size())},
                         {"floor_ms", 1e3 * static_cast<double>(t.last.voxelBytes) / kBandwidth}};
      std::cerr << label << " " << names[k] << ": " << t.medianMs << " ms\n";
    }
    results.push_back(entry);
  };

  for (const char* name : {"lidc2_chest_ct_256x256x133_uint8.raw.gz", "engine_256x256x128_uint8.raw.gz"}) {
    if (syntheticOnly) break;
    const char* dataDir = std::getenv("LWV_SHARED_DATA_DIR");
    const std::filesystem::path path = std::filesystem::path(dataDir ? dataDir : LWV_SHARED_DATA_DIR) / name;
    if (!std::filesystem::exists(path)) continue;
    const auto bundle = lwv::kernel::makeBundle(lwv::kernel::readVolume(path), name, {128, 0.0, lwv::kernel::topology::Measure::Persistence});
    run(name, bundle.volume, &bundle.labels, bundle.branches.size(), settings);
  }
  {
    // The synthetic volume is rendered by GPU renderers only (a CPU frame of it takes minutes).
    const auto volume = synthetic(syntheticSize);
    std::vector<std::shared_ptr<lwv::Renderer>> all = renderers;
    std::vector<std::string> allNames = names;
    renderers.clear();
    names.clear();
    for (std::size_t k = 0; k < all.size(); ++k)
      if (allNames[k] != "cpu") renderers.push_back(all[k]), names.push_back(allNames[k]);
    lwv::RenderSettings onTheFly = settings;  // 16 bytes per voxel of precomputed gradients would not pay here
    onTheFly.gradientMode = lwv::GradientMode::OnTheFly;
    const std::vector<lwv::BranchId> labels = syntheticLabels ? bandLabels(volume, syntheticLabels) : std::vector<lwv::BranchId>{};
    if (!renderers.empty())
      run("synthetic_" + std::to_string(syntheticSize) + "^3", volume, syntheticLabels ? &labels : nullptr,
          std::max(1u, syntheticLabels), onTheFly);
  }
  std::cout << nlohmann::json{{"viewport", {viewport.width, viewport.height}}, {"step", settings.step},
                              {"host_threads", std::thread::hardware_concurrency()}, {"results", results}}
                   .dump(2)
            << "\n";
  return 0;
}
