// lwv topology BUNDLE [--json] · lwv labels BUNDLE -o LABELS.raw · lwv relabel BUNDLE --branches N
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "bundle/assembled_bundle.hpp"
#include "bundle/bundle.hpp"
#include "commands/command.hpp"
#include "commands/topology_options.hpp"
#include "core/common/input_error.hpp"
#include "core/io/atomic_file.hpp"

namespace lwv::cli {

namespace {

nlohmann::json toJson(const lwv::BranchInfo& b, const kernel::topology::BranchMeasures& m) {
  return {{"id", b.id},
          {"parent", b.parent},
          {"kind", lwv::toString(b.kind)},
          {"extremum", {{"index", b.extremum.index}, {"value", b.extremum.value}}},
          {"saddle", {{"index", b.saddle.index}, {"value", b.saddle.value}}},
          {"persistence", b.persistence},
          {"voxels", b.voxels},
          {"hypervolume", m.hypervolume},
          {"depth", m.depth},
          {"importance", m.importance},
          {"range", {b.minValue, b.maxValue}}};
}

}  // namespace

Command addTopologyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("topology", "List the branches of a bundle");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("BUNDLE", *path, "A bundle made by lwv preprocess")->required();
  cmd->add_flag("--json", *json, "One JSON document on stdout");
  return {cmd, [path, json] {
    const auto bundle = kernel::readBundle(*path);
    if (*json) {
      nlohmann::json list = nlohmann::json::array();
      for (std::size_t i = 0; i < bundle.branches.size(); ++i) list.push_back(toJson(bundle.branches[i], bundle.measures[i]));
      std::cout << nlohmann::json{{"measure", kernel::topology::toString(bundle.params.measure)},
                                  {"noise_floor", bundle.noiseFloor},
                                  {"branches", list}}
                       .dump()
                << "\n";
      return 0;
    }
    std::cout << "measure: " << kernel::topology::toString(bundle.params.measure)
              << ", noise floor (persistence): " << bundle.noiseFloor << "\n";
    std::cout << "  id parent kind  persistence     voxels  hypervolume  depth  extremum -> saddle\n";
    for (std::size_t i = 0; i < bundle.branches.size(); ++i) {
      const auto& b = bundle.branches[i];
      const auto& m = bundle.measures[i];
      std::cout << std::setw(4) << b.id << std::setw(7) << b.parent << "  " << std::left << std::setw(5)
                << lwv::toString(b.kind) << std::right << std::setw(12) << b.persistence << std::setw(11) << b.voxels
                << std::setw(13) << std::setprecision(6) << m.hypervolume << std::setw(7) << std::setprecision(3)
                << m.depth << std::setprecision(6) << "  " << b.extremum.value << " -> " << b.saddle.value << "\n";
    }
    return 0;
  }};
}

Command addLabelsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("labels", "Write the labelled volume: one uint16 branch id per voxel, x fastest");
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("BUNDLE", *path, "A bundle made by lwv preprocess")->required();
  cmd->add_option("-o,--out", *out, "LABELS.raw to write")->required();
  return {cmd, [path, out] {
    kernel::refuseOutputOverInput(*out, {*path});
    const auto bundle = kernel::readBundle(*path);
    kernel::writeOutputFile(*out, {reinterpret_cast<const char*>(bundle.labels.data()),
                                   bundle.labels.size() * sizeof(lwv::BranchId)});
    return 0;
  }};
}

Command addRelabelCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("relabel", "Change the number of branches of a bundle without recomputing its tree");
  struct Options {
    std::string path, out;
    SimplifyOptions simplify;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("BUNDLE", o->path, "A bundle made by lwv preprocess")->required();
  o->simplify.addTo(*cmd);
  cmd->add_option("-o,--out", o->out, "Write here instead of replacing BUNDLE");
  cmd->add_flag("--json", o->json, "Timing and branch count as JSON");
  return {cmd, [o] {
    if (o->out.empty() && kernel::isAssembledBundle(o->path))  // before the work, not after it
      throw kernel::InputError(o->path, "an assembled bundle is not rewritten in place (give -o for a bundle file)");
    const auto start = std::chrono::steady_clock::now();
    auto bundle = kernel::readBundle(o->path);
    const auto relabelStart = std::chrono::steady_clock::now();
    auto params = o->simplify.params();
    params.minBlobDepth = bundle.params.minBlobDepth;  // the blobs were separated with it when preprocessing,
    params.noiseSigmas = bundle.params.noiseSigmas;    // and the noise floor fixed
    bundle.relabel(params);
    const double relabelSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - relabelStart).count();
    kernel::writeBundle(bundle, o->out.empty() ? o->path : o->out);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (o->json)
      std::cout << nlohmann::json{{"branches", bundle.branches.size()},
                                  {"timings", {{"relabel", relabelSeconds}, {"total", total}}}}
                       .dump()
                << "\n";
    else
      std::cout << (o->out.empty() ? o->path : o->out) << ": " << bundle.branches.size() << " branches\n";
    return 0;
  }};
}

}  // namespace lwv::cli
