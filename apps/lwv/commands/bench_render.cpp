// lwv bench render BUNDLE [view flags] [--renderer R] [sweep flags] [--json] [--csv F] [--plot F]
// Sweeps step × label mode × ERT × skipping × gradients (on the fly, precomputed) × image scale; per
// setting the median ms/frame and the error against the renderer's reference mode (RMSE, max abs, PSNR
// over premultiplied RGBA; the reference computes gradients on the fly).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bench_render.hpp"
#include "bundle/bundle.hpp"
#include "commands/number_options.hpp"
#include "commands/render_options.hpp"
#include "core/common/input_error.hpp"
#include "core/image/plot.hpp"
#include "core/io/atomic_file.hpp"
#include "core/image/png_writer.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::cli {

namespace {

struct ImageError {
  double rmse = 0, maxAbs = 0, psnr = 0;
};

ImageError compare(const lwv::Image& a, const lwv::Image& b) {
  double sum = 0, maxAbs = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    const double d = static_cast<double>(a.rgba[i]) - b.rgba[i];
    sum += d * d;
    maxAbs = std::max(maxAbs, std::abs(d));
  }
  ImageError e;
  e.rmse = std::sqrt(sum / static_cast<double>(a.rgba.size()));
  e.maxAbs = maxAbs;
  e.psnr = e.rmse > 0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

double medianMs(kernel::RendererSession& session, int frames, lwv::Image& image, std::uint64_t& samples) {
  std::vector<double> ms;
  lwv::RenderStats stats;
  for (int f = 0; f < frames; ++f) {
    image = session.render(&stats);
    ms.push_back(stats.milliseconds);
  }
  samples = stats.samples;
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

}  // namespace

Runner addBenchRender(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("render", "Speed against accuracy of every render knob");
  struct Options {
    std::string bundle, csv, plot;
    ViewOptions view;
    std::string renderer = "cpu";
    std::vector<double> steps{0.25, 0.5, 1.0, 2.0}, ert{0.95, 0.99, 1.0}, scales{0.5, 1.0};
    std::vector<std::string> labelModes{"nearest", "classified"}, skipping{"on", "off"};
    std::vector<std::string> gradients{"on-the-fly", "precomputed"};
    double referenceStep = 0.125;
    int frames = 3;
    bool json = false, noShade = false;
    std::string tf;
  };
  auto o = std::make_shared<Options>();
  o->view.width = 400;
  o->view.height = 300;
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  o->view.addTo(*cmd);
  cmd->add_option("--renderer", o->renderer, "Renderer plugin");
  cmd->add_option("--steps", o->steps, "Steps in voxels")->delimiter(',')->check(within(kernel::ranges::kStep));
  cmd->add_option("--ert", o->ert, "Early-termination thresholds (1 = off)")->delimiter(',')->check(within(kernel::ranges::kEarlyTermination));
  cmd->add_option("--scales", o->scales, "Image scales")->delimiter(',')->check(within(kernel::ranges::kImageScale));
  cmd->add_option("--label-modes", o->labelModes, "nearest,classified")->delimiter(',');
  cmd->add_option("--skipping", o->skipping, "on,off")->delimiter(',');
  cmd->add_option("--gradients", o->gradients, "on-the-fly,precomputed")
      ->delimiter(',')
      ->check(CLI::IsMember({"on-the-fly", "precomputed"}));
  cmd->add_option("--reference-step", o->referenceStep, "Step of the reference image")->check(within(kernel::ranges::kStep));
  cmd->add_option("--frames", o->frames, "Frames per setting (median)")->check(CLI::Range(1, 1000));
  cmd->add_option("--tf", o->tf, "Transfer function file (default: automatic)");
  cmd->add_flag("--no-shade", o->noShade, "No shading");
  cmd->add_flag("--json", o->json, "One JSON document on stdout");
  cmd->add_option("--csv", o->csv, "Also write the table as CSV");
  cmd->add_option("--plot", o->plot, "Also write error against time as a PNG (the Pareto front joined)");
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    const kernel::Bundle bundle = kernel::readBundle(o->bundle);
    const auto spec = o->tf.empty() ? kernel::defaultTransferFunction(bundle.volume.view()) : kernel::readTransferFunction(o->tf);
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    kernel::RendererSession session(host, o->renderer, bundle);
    session.setTables(kernel::tableFrom(spec, bundle.branches.size()));
    const auto camera = o->view.camera(bundle.volume);
    lwv::RenderSettings base;
    base.shading = !o->noShade;

    lwv::RenderSettings refSettings = base;
    refSettings.referenceQuality = true;
    refSettings.step = o->referenceStep;
    session.setView(camera, o->view.viewport(), refSettings);
    lwv::Image reference;
    std::uint64_t refSamples = 0;
    const double refMs = medianMs(session, 1, reference, refSamples);

    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::pair<double, double>> points;
    for (double step : o->steps)
      for (const auto& mode : o->labelModes)
        for (double ert : o->ert)
          for (const auto& skip : o->skipping)
            for (const auto& gradient : o->gradients)
            for (double scale : o->scales) {
              lwv::RenderSettings s = base;
              s.gradientMode = gradient == "precomputed" ? lwv::GradientMode::Precomputed : lwv::GradientMode::OnTheFly;
              s.step = step;
              s.labelMode = mode == "classified" ? lwv::LabelMode::Classified : lwv::LabelMode::Nearest;
              s.earlyTermination = ert >= 1.0 ? 2.0 : ert;
              s.emptySpaceSkipping = skip == "on";
              s.imageScale = scale;
              session.setView(camera, o->view.viewport(), s);
              lwv::Image image;
              std::uint64_t samples = 0;
              const double ms = medianMs(session, o->frames, image, samples);
              const ImageError e = compare(image, reference);
              rows.push_back({{"step", step}, {"label_mode", mode}, {"ert", ert}, {"skipping", skip == "on"},
                              {"gradients", gradient}, {"image_scale", scale}, {"ms", ms}, {"samples", samples}, {"rmse", e.rmse},
                              {"max_abs", e.maxAbs}, {"psnr", std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nlohmann::json("inf")}});
              points.emplace_back(ms, std::max(e.rmse, 1e-7));
            }
    // Pareto front: no faster setting has a smaller error.
    std::vector<std::pair<double, double>> front = points;
    std::sort(front.begin(), front.end());
    std::vector<std::pair<double, double>> pareto;
    for (const auto& p : front)
      if (pareto.empty() || p.second < pareto.back().second) pareto.push_back(p);
    for (auto& r : rows)
      r["pareto"] = std::find(pareto.begin(), pareto.end(), std::make_pair(r["ms"].get<double>(),
                                                                          std::max(r["rmse"].get<double>(), 1e-7))) != pareto.end();
    const nlohmann::json out{{"bundle", o->bundle},     {"renderer", o->renderer},    {"width", o->view.width},
                             {"height", o->view.height}, {"reference_ms", refMs},      {"reference_step", o->referenceStep},
                             {"settings", rows}};
    if (!o->csv.empty()) {
      std::ostringstream csv;
      csv << "step,label_mode,ert,skipping,gradients,image_scale,ms,samples,rmse,max_abs,psnr,pareto\n";
      for (const auto& r : rows)
        csv << r["step"] << "," << r["label_mode"].get<std::string>() << "," << r["ert"] << "," << r["skipping"] << ","
            << r["gradients"].get<std::string>() << "," << r["image_scale"] << "," << r["ms"] << "," << r["samples"] << "," << r["rmse"] << "," << r["max_abs"] << ","
            << (r["psnr"].is_string() ? std::string("inf") : r["psnr"].dump()) << "," << r["pareto"] << "\n";
      kernel::writeOutputFile(o->csv, csv.str());
    }
    if (!o->plot.empty()) {
      kernel::PlotSpec plot;
      plot.title = "rmse against ms per frame, " + o->renderer + " renderer (pareto front joined)";
      plot.xLabel = "ms per frame";
      plot.yLabel = "rmse vs reference";
      plot.series.push_back({points, {0.2f, 0.4f, 0.8f}, false});
      plot.series.push_back({pareto, {0.85f, 0.2f, 0.1f}, true});
      kernel::writePng(plotLogLog(plot), o->plot);
    }
    std::cout << (o->json ? out.dump() : out.dump(2)) << "\n";
    return 0;
  };
}

}  // namespace lwv::cli
