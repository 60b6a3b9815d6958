// lwv render BUNDLE --out IMAGE.png [view flags] [render flags] [--frames N] [--stats] [--branch-map MAP.png]
//            [--branch-map-json IDS.json]
#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "bundle/susan_cache.hpp"
#include "commands/command.hpp"
#include "commands/render_options.hpp"
#include "core/common/input_error.hpp"
#include "features/histogram2d.hpp"
#include "render/branch_map.hpp"
#include "render/transfer_function_2d_spec.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/atomic_file.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::cli {

namespace {

// The branch under each pixel, for scripts that place strokes on a branch or read what a pixel shows.
/// The --branch-map-json document: {"width","height","ids":[row-major branch id or -1]}.
std::string branchIdsJson(std::uint32_t width, std::uint32_t height, const std::vector<std::uint16_t>& dominant) {
  nlohmann::json ids = nlohmann::json::array();
  for (const std::uint16_t id : dominant) ids.push_back(id == 0xFFFF ? -1 : static_cast<int>(id));
  return nlohmann::json{{"width", width}, {"height", height}, {"ids", ids}}.dump() + "\n";
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a bundle with local transfer functions to a PNG");
  struct Options {
    std::string bundle, out, branchMap, branchMapJson, tf2d;
    ViewOptions view;
    RenderOptions render;
    int frames = 1;
    bool stats = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  cmd->add_option("-o,--out", o->out, "PNG to write (alpha = accumulated opacity)")->required();
  o->view.addTo(*cmd);
  o->view.addPresetTo(*cmd);
  o->render.addTo(*cmd);
  cmd->add_option("--frames", o->frames, "Render this many frames (the median time is reported)")->check(CLI::Range(1, 100000));
  cmd->add_flag("--stats", o->stats, "Timing and sample counts as one JSON document on stdout");
  cmd->add_option("--tf2d", o->tf2d,
                  "2-D transfer-function widgets over intensity × SUSAN or gradient magnitude (JSON), added to the 1-D tables");
  cmd->add_option("--branch-map", o->branchMap,
                  "Also write a PNG of the topology under this view: each pixel in the colour of its dominant branch");
  cmd->add_option("--branch-map-json", o->branchMapJson,
                  "Also write the dominant branch of every pixel as JSON: {\"width\",\"height\",\"ids\":[row-major id or -1]}");
  return {cmd, [o] {
    for (const auto& output : {o->out, o->branchMap, o->branchMapJson}) kernel::refuseOutputOverInput(output, {o->bundle, o->render.tf, o->tf2d});
    kernel::Bundle bundle = kernel::readBundle(o->bundle);
    const auto spec = o->render.transferFunction(bundle.volume);
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    kernel::FeatureField property;  // the second property, when 2-D widgets are given
    kernel::TransferFunction2DSpec widgets;
    if (!o->tf2d.empty()) {
      widgets = kernel::readTransferFunction2D(o->tf2d);
      property = widgets.property == "susan" ? kernel::susanFeature(kernel::ensureSusan(bundle, o->bundle, widgets.susan))
                                             : kernel::gradientMagnitude(bundle.volume);
    }
    kernel::RendererSession session(host, o->render.renderer, bundle, property.values.empty() ? nullptr : property.values.data());
    session.setTables(kernel::tableFrom(spec, bundle.branches.size()));
    if (!o->tf2d.empty()) session.setTransferFunction2D(widgets.function);
    session.setView(o->view.camera(bundle.volume, o->bundle), o->view.viewport(), o->render.settings());
    std::vector<double> ms;
    lwv::RenderStats stats;
    lwv::Image image;
    for (int f = 0; f < o->frames; ++f) {
      image = session.render(&stats);
      ms.push_back(stats.milliseconds);
    }
    kernel::OutputBatch outputs;  // the image and its branch maps together, or none of them
    outputs.add(o->out, kernel::encodePng(image, o->out));
    if (!o->branchMap.empty() || !o->branchMapJson.empty()) {
      std::vector<std::uint16_t> dominant;
      lwv::Image map = kernel::branchMap(session, &dominant);
      kernel::drawBranchMapLegend(map, dominant);  // which colour is which branch
      if (!o->branchMap.empty()) outputs.add(o->branchMap, kernel::encodePng(map, o->branchMap));
      if (!o->branchMapJson.empty()) outputs.add(o->branchMapJson, branchIdsJson(map.width, map.height, dominant));
    }
    outputs.commit();
    if (o->stats) {
      std::sort(ms.begin(), ms.end());
      const double median = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
      std::cout << nlohmann::json{{"renderer", session.name()}, {"frames", o->frames}, {"median_ms", median},
                                  {"min_ms", ms.front()},        {"rays", stats.rays},   {"samples", stats.samples},
                                  {"width", image.width},        {"height", image.height},
                                  {"layout", stats.voxelLayout}, {"gradients", stats.gradients},
                                  {"voxel_bytes", stats.voxelBytes}}
                       .dump()
                << "\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
