// lwv histogram2d BUNDLE --space is|igm --out H.png [--json] [--branches ID,...] [--radius δ]
//     [--threshold T] [--k K]
// The PNG is a plot: log-scaled counts (the background's columns, those the grid's border fills,
// tinted and kept from setting the scale), axes with ticks in the volume's units and the
// property's. The IS space leaves out the border voxels whose SUSAN mask leaves the grid (the
// paper gives them the largest response: a false top row). The IS space computes the 3-D SUSAN field when no cache of it made with these parameters exists,
// and caches it beside the bundle, never in it (bundle/susan_cache.hpp).
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "bundle/susan_cache.hpp"
#include "commands/command.hpp"
#include "commands/number_options.hpp"
#include "core/common/input_error.hpp"
#include "features/histogram2d.hpp"
#include "core/image/png_writer.hpp"
#include "core/io/atomic_file.hpp"

namespace lwv::cli {

namespace {

nlohmann::json backgroundColumns(const kernel::Histogram2D& h) {
  if (h.backgroundLo < 0) return nullptr;
  return {h.backgroundLo, h.backgroundHi};
}

}  // namespace

Command addHistogram2dCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("histogram2d", "The intensity–SUSAN (IS) or intensity–gradient-magnitude (IGM) 2-D histogram");
  struct Options {
    std::string bundle, space, out;
    bool json = false;
    std::vector<int> branches;
    kernel::SusanParams susan;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->bundle, "A bundle made by lwv preprocess")->required();
  cmd->add_option("--space", o->space, "is (intensity × SUSAN response) or igm (intensity × gradient magnitude)")
      ->required()
      ->check(CLI::IsMember({"is", "igm"}));
  cmd->add_option("-o,--out", o->out, "PNG: a plot of 256 × 256 bins, log-scaled counts, intensity left to right, property upward, with axes")
      ->required();
  cmd->add_option("--branches", o->branches, "Count only the voxels of these branches (ids as lwv topology lists them)")
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", o->json, "Also print {space, x, y, counts: 256 rows × 256 columns of raw counts} on stdout");
  cmd->add_option("--radius", o->susan.radius, "SUSAN mask radius δ in voxels (default 4: 251 voxels)")->check(within(kernel::ranges::kSusanRadius));
  cmd->add_option("--threshold", o->susan.threshold, "SUSAN intensity threshold T on [0,255] (10 for CT, 20 for noisy MR)")
      ->check(within(kernel::ranges::kSusanThreshold));
  cmd->add_option("--k", o->susan.k, "SUSAN geometric threshold gt = k · mask size (default 0.75)")->check(within(kernel::ranges::kSusanK));
  return {cmd, [o] {
    kernel::refuseOutputOverInput(o->out, {o->bundle});
    kernel::Bundle bundle = kernel::readBundle(o->bundle);
    const bool is = o->space == "is";
    const kernel::FeatureField property =
        is ? kernel::susanFeature(kernel::ensureSusan(bundle, o->bundle, o->susan)) : kernel::gradientMagnitude(bundle.volume);
    kernel::HistogramMask mask;
    if (is) mask.borderReach = kernel::susanReach(o->susan.radius);
    for (int id : o->branches) {
      if (id >= static_cast<int>(bundle.branches.size())) {
        std::ostringstream why;
        why << "has " << bundle.branches.size() << " branches: there is no branch " << id;
        throw kernel::InputError(o->bundle, why.str());
      }
      mask.branches.push_back(static_cast<lwv::BranchId>(id));
    }
    mask.labels = &bundle.labels;
    const auto histogram = kernel::histogram2d(bundle.volume, property,
                                               is ? kernel::FeatureSpace::IntensitySusan : kernel::FeatureSpace::IntensityGradient, mask);
    std::ostringstream title;
    title << std::setprecision(4);
    if (is) title << "SUSAN response (USAN area deficit, voxels; gt = " << property.maxValue << ")";
    else title << "gradient magnitude (intensity on 0-255 per world unit)";
    kernel::writePng(kernel::histogramPlot(histogram, title.str()), o->out);
    if (o->json) {
      nlohmann::json rows = nlohmann::json::array();
      for (int r = 0; r < 256; ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (int c = 0; c < 256; ++c) row.push_back(histogram.at(r, c));
        rows.push_back(std::move(row));
      }
      std::cout << nlohmann::json{{"space", o->space}, {"x", "intensity"}, {"y", is ? "susan" : "gradient"},
                                  {"y_max", histogram.yMax}, {"x_range", {histogram.xMin, histogram.xMax}},
                                  {"excluded", {{"border", histogram.excludedBorder}, {"outside_branches", histogram.excludedBranches}}},
                                  {"background_columns", backgroundColumns(histogram)}, {"counts", rows}}
                       .dump()
                << "\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
