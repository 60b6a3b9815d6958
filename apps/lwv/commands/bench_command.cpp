// lwv bench topology (VOLUME [volume flags] | --generate N [--seed S]) [--repeat K] [--ties T] [--threads N] [--json]  (also: bench render, inference, susan, split, bundle)
// Median seconds per preprocessing stage over K runs, and peak memory per voxel.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "commands/bench_bundle.hpp"
#include "commands/bench_inference.hpp"
#include "commands/bench_render.hpp"
#include "commands/bench_split.hpp"
#include "commands/command.hpp"
#include "commands/synthetic_volume.hpp"
#include "commands/volume_options.hpp"
#include "topology/parallel.hpp"
#include "topology/topology.hpp"

namespace lwv::cli {

namespace {

std::uint64_t peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
}

std::uint64_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Benchmarks (median of repeated runs)");
  cmd->require_subcommand(1);
  auto* topology = cmd->add_subcommand("topology", "Preprocessing stages of one volume");
  struct Options {
    VolumeOptions volume;
    int repeat = 5;
    bool json = false;
    std::string ties = "geometry";
    unsigned threads = 16;
    std::uint32_t generate = 0, seed = 1;
  };
  auto o = std::make_shared<Options>();
  o->volume.addTo(*topology, false);
  topology->add_option("--generate", o->generate, "Instead of a file: a synthetic N³ uint8 scan (as bench bundle's)")
      ->check(CLI::Range(8, 2048));
  topology->add_option("--seed", o->seed, "The synthetic scan's seed")->check(CLI::Range(0u, 1000000u));
  topology->add_option("--repeat", o->repeat, "Runs (the median is reported)")->check(CLI::Range(1, 1000));
  topology->add_flag("--json", o->json, "One JSON document on stdout");
  topology->add_option("--ties", o->ties, "Order of equal values: geometry (the default) or index")
      ->check(CLI::IsMember({"geometry", "index"}));
  topology->add_option("--threads", o->threads, "At most this many threads (default 16; never more than the cores)")
      ->check(CLI::Range(1, 16));
  const Runner render = addBenchRender(*cmd), inference = addBenchInference(*cmd), susan = addBenchSusan(*cmd),
               split = addBenchSplit(*cmd), bundle = addBenchBundle(*cmd);
  return {cmd, [o, render, inference, susan, split, bundle, topology] {
    if (!topology->parsed()) {
      for (const Runner& r : {render, inference, susan, split, bundle})
        if (const int rc = r(); rc >= 0) return rc;
      return 2;
    }
    if (o->volume.path.empty() == (o->generate == 0)) {
      std::cerr << "lwv bench topology: give a VOLUME or --generate N, not both (see lwv bench topology --help)\n";
      return 2;
    }
    kernel::topology::topologyThreadLimit() = o->threads;
    const kernel::Volume volume = o->generate ? syntheticVolume(o->generate, o->seed) : o->volume.read();
    const std::string name =
        o->generate ? "synthetic " + std::to_string(o->generate) + "^3 (seed " + std::to_string(o->seed) + ")" : o->volume.path;
    const std::uint64_t baseline = residentBytes();
    std::map<std::string, std::vector<double>> stages;
    std::vector<std::string> stageOrder;
    std::vector<double> totals;
    std::uint64_t critical = 0, branches = 0;
    for (int run = 0; run < o->repeat; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const auto t = kernel::topology::computeTopology(
          volume, {}, {o->ties == "index" ? kernel::topology::Ties::Index : kernel::topology::Ties::Geometry});
      totals.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      for (const auto& [name, seconds] : t.timings) {
        if (!stages.count(name)) stageOrder.push_back(name);
        stages[name].push_back(seconds);
      }
      critical = t.nodes.size();
      branches = t.decomposition.branches.size();
    }
    const double peakPerVoxel =
        static_cast<double>(peakResidentBytes() - std::min(baseline, peakResidentBytes())) / static_cast<double>(volume.size());
    nlohmann::json medians = nlohmann::json::object();
    for (const auto& name : stageOrder) medians[name] = median(stages[name]);
    const nlohmann::json out{{"volume", name},
                             {"dims", volume.dims},
                             {"voxels", volume.size()},
                             {"repeat", o->repeat},
                             {"ties", o->ties},
                             {"threads", kernel::topology::topologyThreads()},
                             {"median_seconds", medians},
                             {"median_total_seconds", median(totals)},
                             {"peak_bytes_per_voxel", peakPerVoxel},
                             {"critical_nodes", critical},
                             {"full_branches", branches}};
    if (o->json) {
      std::cout << out.dump() << "\n";
    } else {
      std::cout << out.dump(2) << "\n";
    }
    return 0;
  }};
}

}  // namespace lwv::cli
