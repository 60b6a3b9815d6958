// lwv bench split BUNDLE [view flags] [--renderer R] [--stroke X0,Y0,X1,Y1] [--repeat K] [--json]
// A split stroke (default: vertical through the image centre, over the middle third of its
// height): the cut itself (trace, knife, geodesic partition, records), then showing it (the
// regions' update and the renderer's new scene), then its undo; medians of K runs. Issue 20's bar:
// the split answers in ≤ 200 ms on a 256³ volume on a 2-core machine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench_split.hpp"
#include "bundle/bundle.hpp"
#include "commands/bench_timing.hpp"
#include "commands/render_options.hpp"
#include "core/common/input_error.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"
#include "render/transfer_function_spec.hpp"
#include "editing/splits/stroke_split.hpp"

namespace lwv::cli {

Runner addBenchSplit(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("split", "A split stroke across the image centre: cut, show, undo");
  struct Options {
    std::string bundle;
    ViewOptions view;
    RenderOptions render;
    std::vector<double> stroke;
    int repeat = 7;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  o->view.addTo(*cmd);
  o->render.addTo(*cmd);
  cmd->add_option("--stroke", o->stroke, "The stroke's ends in image pixels: X0,Y0,X1,Y1")->delimiter(',')->expected(4);
  cmd->add_option("--repeat", o->repeat, "Runs (medians reported)")->check(CLI::Range(1, 1000));
  cmd->add_flag("--json", o->json, "One JSON document on stdout");
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    const kernel::Bundle bundle = kernel::readBundle(o->bundle);
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    kernel::RendererSession session(host, o->render.renderer, bundle);
    const auto table = kernel::tableFrom(o->render.transferFunction(bundle.volume), bundle.branches.size());
    session.setTables(table);
    session.setView(o->view.camera(bundle.volume), o->view.viewport(), o->render.settings());
    const double w = o->view.width, h = o->view.height;
    std::vector<double> ends = o->stroke.empty() ? std::vector<double>{w / 2, h / 3, w / 2, 2 * h / 3} : o->stroke;
    for (std::size_t k = 0; k < 4; ++k)
      if (!std::isfinite(ends[k]) || ends[k] < 0 || ends[k] >= (k % 2 ? h : w))
        throw kernel::InputError("--stroke", "its ends must lie in the " + std::to_string(o->view.width) + "x" + std::to_string(o->view.height) + " image");
    std::vector<lwv::PixelPoint> stroke;
    const int steps = static_cast<int>(std::ceil(std::hypot(ends[2] - ends[0], ends[3] - ends[1])));
    for (int i = 0; i <= steps; ++i) {
      const double t = steps ? static_cast<double>(i) / steps : 0.0;
      stroke.push_back({ends[0] + t * (ends[2] - ends[0]), ends[1] + t * (ends[3] - ends[1])});
    }
    std::vector<double> cutMs, showMs, undoMs, totalMs;
    std::shared_ptr<const kernel::BranchSplit> split;
    for (int r = 0; r < o->repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      split = kernel::splitUnderStroke(stroke, session, table, "the stroke");
      cutMs.push_back(msSince(start));
      auto grown = table;  // the table a split makes: the new row a copy of the cut branch's
      grown.resizeRows(table.rows() + 1);
      std::copy(table.row(split->from), table.row(split->from) + table.bins(), grown.row(split->to));
      grown.style(split->to) = table.style(split->from);
      const auto t1 = std::chrono::steady_clock::now();
      session.setSplits({split});
      session.setTables(grown);
      showMs.push_back(msSince(t1));
      totalMs.push_back(msSince(start));
      const auto t2 = std::chrono::steady_clock::now();
      session.setSplits({});
      session.setTables(table);
      undoMs.push_back(msSince(t2));
    }
    const nlohmann::json out{{"bundle", o->bundle},
                             {"renderer", o->render.renderer},
                             {"dims", bundle.volume.dims},
                             {"width", o->view.width},
                             {"height", o->view.height},
                             {"stroke_pixels", stroke.size()},
                             {"branch", split->from},
                             {"branch_voxels", split->fromBefore.voxels},
                             {"moved_voxels", split->voxels.size()},
                             {"median_ms", {{"cut", upperMedian(cutMs)}, {"show", upperMedian(showMs)}, {"total", upperMedian(totalMs)},
                                            {"undo", upperMedian(undoMs)}}}};
    std::cout << (o->json ? out.dump() : out.dump(2)) << "\n";
    return 0;
  };
}

}  // namespace lwv::cli
