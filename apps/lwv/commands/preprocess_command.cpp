// lwv preprocess VOLUME [volume flags] [--branches N] [--persistence P] [--measure M] [--ties T]
//                [--min-blob-depth D] -o BUNDLE [--json]
#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bundle/bundle.hpp"
#include "commands/command.hpp"
#include "commands/progress_bar.hpp"
#include "commands/topology_options.hpp"
#include "commands/volume_options.hpp"
#include "core/io/atomic_file.hpp"

namespace lwv::cli {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Command addPreprocessCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("preprocess", "Contour tree, branch decomposition and labels, as a bundle");
  struct Options {
    VolumeOptions volume;
    SimplifyOptions simplify;
    std::string out;
    bool json = false;
    bool progress = false;
  };
  auto o = std::make_shared<Options>();
  o->volume.addTo(*cmd);
  o->simplify.addTo(*cmd);
  o->simplify.addPreprocessTo(*cmd);
  cmd->add_option("-o,--out", o->out, "The bundle to write (.lwv)")->required();
  cmd->add_flag("--json", o->json, "Stage timings (seconds) as one JSON document on stdout");
  cmd->add_flag("--progress", o->progress, "Report each stage on stderr even when it is not a terminal");
  return {cmd, [o] {
    kernel::refuseOutputOverInput(o->out, {o->volume.path});
    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar("preprocess", o->progress);
    bar.update("read", 0.0);
    kernel::Volume volume = o->volume.read();
    const double readSeconds = secondsSince(start);
    kernel::topology::StageTimings timings;
    const auto bundle = kernel::makeBundle(std::move(volume), std::filesystem::path(o->volume.path).filename().string(),
                                           o->simplify.params(),
                                           [&](const std::string& stage, double f) { bar.update(stage, f); }, &timings,
                                           o->simplify.tieOrder());
    bar.update("write", 0.99);
    const auto writeStart = std::chrono::steady_clock::now();
    kernel::writeBundle(bundle, o->out);
    const double writeSeconds = secondsSince(writeStart);
    bar.finish();
    nlohmann::json t = nlohmann::json::object();
    t["read"] = readSeconds;
    double topologySeconds = 0;
    for (const auto& [stage, seconds] : timings) {
      t[stage] = seconds;
      topologySeconds += seconds;
    }
    t["topology"] = topologySeconds;
    t["write"] = writeSeconds;
    t["total"] = secondsSince(start);
    if (o->json) {
      std::cout << nlohmann::json{{"timings", t},
                                  {"voxels", bundle.volume.size()},
                                  {"critical_nodes", bundle.criticalNodes},
                                  {"full_branches", bundle.decomposition.branches.size()},
                                  {"branches", bundle.branches.size()}}
                       .dump()
                << "\n";
    } else {
      std::cout << o->out << ": " << bundle.branches.size() << " branches (of " << bundle.decomposition.branches.size()
                << "), " << bundle.criticalNodes << " critical points, " << t["total"].get<double>() << " s\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
