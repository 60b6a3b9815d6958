// lwv bench inference BUNDLE [view flags] [--renderer R] [--repeat K] [--json]
// Feature inference for a 200-pixel stroke across the image centre: graph-cut seeds, the seeds'
// rays through the renderer, working set and clusters; medians of K runs per stage.
#include <algorithm>
#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench_inference.hpp"
#include "bundle/bundle.hpp"
#include "commands/bench_timing.hpp"
#include "commands/render_options.hpp"
#include "editing/branch_sets.hpp"
#include "editing/inference/feature_inference.hpp"
#include "editing/inference/seed_pixels.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::cli {

Runner addBenchInference(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("inference", "Feature inference for a 200-pixel stroke");
  struct Options {
    std::string bundle;
    ViewOptions view;
    std::string renderer = "cpu";
    int repeat = 11;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  o->view.addTo(*cmd);
  cmd->add_option("--renderer", o->renderer, "Renderer plugin");
  cmd->add_option("--repeat", o->repeat, "Runs (medians reported)")->check(CLI::Range(1, 1000));
  cmd->add_flag("--json", o->json, "One JSON document on stdout");
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    const kernel::Bundle bundle = kernel::readBundle(o->bundle);
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    kernel::RendererSession session(host, o->renderer, bundle);
    session.setTables(kernel::tableFrom(kernel::defaultTransferFunction(bundle.volume.view()), bundle.branches.size()));
    session.setView(o->view.camera(bundle.volume), o->view.viewport(), {});
    const lwv::Image image = session.render();
    // A 200-pixel horizontal stroke through the centre, gently waving.
    std::vector<lwv::PixelPoint> stroke;
    const double cx = o->view.width / 2.0, cy = o->view.height / 2.0;
    for (int i = 0; i < 200; ++i) stroke.push_back({cx - 100 + i, cy + 6 * std::sin(i / 15.0)});
    const kernel::BranchSets sets;
    std::vector<double> seedsMs, traceMs, inferMs, totalMs;
    std::size_t seedCount = 0, samples = 0, working = 0;
    for (int r = 0; r < o->repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const auto seeds = kernel::seedPixels(image, stroke);
      seedsMs.push_back(msSince(start));
      const auto t1 = std::chrono::steady_clock::now();
      const auto traces = session.trace(seeds);
      traceMs.push_back(msSince(t1));
      const auto t2 = std::chrono::steady_clock::now();
      const auto inference = kernel::inferFeatures(traces, {sets.locks, sets.groups}, lwv::Scope::Local, bundle.branches.size());
      inferMs.push_back(msSince(t2));
      totalMs.push_back(msSince(start));
      seedCount = seeds.size();
      samples = 0;
      for (const auto& t : traces) samples += t.samples.size();
      working = inference.workingBranch;
    }
    const nlohmann::json out{{"bundle", o->bundle},
                             {"renderer", o->renderer},
                             {"width", o->view.width},
                             {"height", o->view.height},
                             {"stroke_pixels", stroke.size()},
                             {"seeds", seedCount},
                             {"samples", samples},
                             {"working_branch", working},
                             {"median_ms", {{"graph_cut", upperMedian(seedsMs)}, {"trace", upperMedian(traceMs)},
                                            {"infer", upperMedian(inferMs)}, {"total", upperMedian(totalMs)}}}};
    std::cout << (o->json ? out.dump() : out.dump(2)) << "\n";
    return 0;
  };
}

}  // namespace lwv::cli
