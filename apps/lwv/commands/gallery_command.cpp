// lwv gallery BUNDLE --out DIR [--method reveal|vpt] [--from CANDIDATE.json [--bump K]] [view flags]
//     [render flags] [--rmse R]
// Writes the six candidates of one design-gallery iteration: DIR/candidate-N.png (progressive
// thumbnail) and DIR/candidate-N.json (its transfer function, loadable by --tf, with the bumps),
// DIR/gallery.png (a contact sheet) and DIR/gallery.json (peaks, bumps, iteration, frames, final
// RMSE and what each candidate shows, the number of distinct candidates). Without --from: the
// first iteration — reveal (the default): each candidate reveals one material, chosen for diverse
// images; vpt: the paper's, one bump lowered per candidate. With --from: the chosen candidate
// refined, six heights of one bump (by default the next one).
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "commands/command.hpp"
#include "commands/number_options.hpp"
#include "commands/render_options.hpp"
#include "core/common/input_error.hpp"
#include "editing/gallery/contact_sheet.hpp"
#include "editing/gallery/design_gallery.hpp"
#include "editing/gallery/reveal.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/bounded_read.hpp"
#include "render/plugins/plugin_host.hpp"
#include "render/renderer_session.hpp"

namespace lwv::cli {

namespace {

nlohmann::json bumpsJson(const std::vector<kernel::GalleryBump>& bumps) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& b : bumps)
    out.push_back({{"center", b.center}, {"height", b.height}, {"color", b.color}, {"thickness", b.thickness}, {"background", b.background}});
  return out;
}

struct Chosen {
  std::vector<kernel::GalleryBump> bumps;
  int iteration = 0;
};

Chosen readChosen(const std::string& file) {
  const std::string text = kernel::readBoundedFile(file);
  try {
    const auto j = nlohmann::json::parse(text);
    Chosen c;
    c.iteration = j.at("gallery").at("iteration").get<int>();
    for (const auto& b : j.at("gallery").at("bumps")) {
      kernel::GalleryBump bump{b.at("center").get<double>(), b.at("height").get<double>(), b.at("color").get<std::array<float, 3>>(),
                               b.value("thickness", 1.0), b.value("background", false)};
      if (!(bump.center >= 0 && bump.center <= 1 && bump.height >= 0 && bump.height <= 1))
        throw kernel::InputError(file, "a bump's center or height is outside [0,1]");
      if (!(bump.thickness >= 1 && bump.thickness <= 1e6)) throw kernel::InputError(file, "a bump's thickness is outside [1, 1e6] voxels");
      c.bumps.push_back(bump);
    }
    if (c.bumps.empty()) throw kernel::InputError(file, "the candidate has no bumps");
    return c;
  } catch (const nlohmann::json::exception& e) {
    throw kernel::InputError(file, std::string("not a gallery candidate (") + e.what() + ")");
  }
}

}  // namespace

Command addGalleryCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("gallery", "Six candidate transfer functions from the histogram's peaks, rendered as thumbnails");
  struct Options {
    std::string bundle, out, from, method = "reveal";
    int bump = -1;
    double rmse = 0.004;
    ViewOptions view;
    RenderOptions render;
  };
  auto o = std::make_shared<Options>();
  o->view.width = 320, o->view.height = 240;
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  cmd->add_option("-o,--out", o->out, "Folder for candidate-N.png / .json and gallery.json")->required();
  cmd->add_option("--method", o->method,
                  "reveal (default: each candidate reveals one material, the others faint, chosen for diverse images) or vpt "
                  "(the paper's: one bump lowered per candidate)")
      ->check(CLI::IsMember({"reveal", "vpt"}));
  cmd->add_option("--from", o->from, "A candidate JSON of an earlier iteration: refine it");
  cmd->add_option("--bump", o->bump, "With --from: the bump to vary (default: the next one)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--rmse", o->rmse, "Progressive rendering stops when two frames differ less (grey RMSE)")->check(within(kernel::ranges::kRmse));
  o->view.addTo(*cmd);
  o->render.addTo(*cmd);
  return {cmd, [o] {
    const kernel::Bundle bundle = kernel::readBundle(o->bundle);
    const auto method = o->method == "vpt" ? kernel::GalleryMethod::Vpt : kernel::GalleryMethod::Reveal;
    kernel::PluginHost host;
    host.loadFrom(kernel::defaultPluginFolders());
    kernel::RendererSession renderer(host, o->render.renderer, bundle);
    renderer.setView(o->view.camera(bundle.volume), o->view.viewport(), o->render.settings());
    int iteration = 0, refined = -1;
    std::vector<std::vector<kernel::GalleryBump>> candidates;
    std::vector<kernel::GalleryBump> bumps;
    if (o->from.empty()) {
      auto first = kernel::firstIteration(method, bundle.volume.view(), renderer);
      bumps = std::move(first.bumps), candidates = std::move(first.candidates);
    } else {
      const Chosen chosen = readChosen(o->from);
      iteration = chosen.iteration + 1;
      refined = o->bump >= 0 ? o->bump : chosen.iteration % static_cast<int>(chosen.bumps.size());
      if (refined >= static_cast<int>(chosen.bumps.size()))
        throw kernel::InputError(o->from, "has " + std::to_string(chosen.bumps.size()) + " bumps, not a bump " + std::to_string(refined));
      candidates = kernel::refineCandidates(chosen.bumps, static_cast<std::size_t>(refined));
      bumps = chosen.bumps;
    }
    if (candidates.empty()) throw kernel::InputError(o->bundle, "the histogram has no peaks (a constant volume)");
    std::filesystem::create_directories(o->out);
    std::vector<double> peaks;
    for (const auto& b : bumps) peaks.push_back(b.center);
    nlohmann::json summary{{"bundle", o->bundle}, {"method", o->from.empty() ? o->method : "refine"}, {"peaks", peaks},
                           {"bumps", bumpsJson(bumps)}, {"iteration", iteration}, {"candidates", nlohmann::json::array()}};
    const lwv::Image box = kernel::boxSilhouette(renderer);
    std::vector<lwv::Image> thumbnails;
    std::vector<std::string> captions;
    if (refined >= 0) summary["refined_bump"] = refined;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const auto spec = kernel::specOf(candidates[i]);
      renderer.setTables(kernel::tableFrom(spec, bundle.branches.size()));
      const auto result = kernel::renderProgressively(renderer, o->rmse);
      const std::string name = "candidate-" + std::to_string(i);
      kernel::writePng(result.image, std::filesystem::path(o->out) / (name + ".png"));
      nlohmann::json points = nlohmann::json::array();
      for (const auto& p : spec.points) points.push_back(p);
      nlohmann::json tf{{"points", points}, {"gallery", {{"iteration", iteration}, {"bumps", bumpsJson(candidates[i])}}}};
      kernel::writeOutputFile(std::filesystem::path(o->out) / (name + ".json"), tf.dump() + "\n");
      const auto content = kernel::contentOf(result.image, box);
      summary["candidates"].push_back({{"png", name + ".png"}, {"tf", name + ".json"}, {"frames", result.frames}, {"rmse", result.lastRmse},
                                       {"shows", kernel::toString(content)}});
      captions.push_back(std::to_string(i) + " " + kernel::toString(content));
      thumbnails.push_back(result.image);
    }
    summary["distinct"] = kernel::distinctImages(thumbnails);
    summary["structure"] = std::count_if(summary["candidates"].begin(), summary["candidates"].end(),
                                         [](const nlohmann::json& c) { return c["shows"] == "structure"; });
    kernel::writePng(kernel::contactSheet(thumbnails, captions), std::filesystem::path(o->out) / "gallery.png");
    kernel::writeOutputFile(std::filesystem::path(o->out) / "gallery.json", summary.dump(2) + "\n");
    std::cout << summary.dump() << "\n";
    return 0;
  }};
}

}  // namespace lwv::cli
