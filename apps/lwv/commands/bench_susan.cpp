// lwv bench susan VOLUME [volume flags] [--radius δ] [--threshold T] [--threads N] [--repeat K]
// Median seconds of the 3-D SUSAN field over K runs, and voxels per second.
#include <algorithm>
#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/bench_inference.hpp"
#include "commands/number_options.hpp"
#include "commands/volume_options.hpp"
#include "features/susan.hpp"

namespace lwv::cli {

Runner addBenchSusan(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("susan", "The 3-D SUSAN edge response of one volume");
  struct Options {
    VolumeOptions volume;
    kernel::SusanParams params;
    unsigned threads = 0;
    int repeat = 3;
  };
  auto o = std::make_shared<Options>();
  o->volume.addTo(*cmd);
  cmd->add_option("--radius", o->params.radius, "Mask radius δ in voxels")->check(within(kernel::ranges::kSusanRadius));
  cmd->add_option("--threshold", o->params.threshold, "Intensity threshold T on [0,255]")->check(within(kernel::ranges::kSusanThreshold));
  cmd->add_option("--threads", o->threads, "Worker threads (0 = one per core)");
  cmd->add_option("--repeat", o->repeat, "Runs (the median is reported)")->check(CLI::Range(1, 1000));
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    const kernel::Volume volume = o->volume.read();
    std::vector<double> seconds;
    for (int r = 0; r < o->repeat; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const auto field = kernel::computeSusan(volume, o->params, o->threads);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(seconds.begin(), seconds.end());
    const double median = seconds[seconds.size() / 2];
    std::cout << nlohmann::json{{"volume", o->volume.path},
                                {"dims", volume.dims},
                                {"radius", o->params.radius},
                                {"mask_voxels", kernel::susanMask(o->params.radius).size()},
                                {"threshold", o->params.threshold},
                                {"threads", o->threads},
                                {"repeat", o->repeat},
                                {"median_seconds", median},
                                {"voxels_per_second", static_cast<double>(volume.size()) / median}}
                     .dump()
              << "\n";
    return 0;
  };
}

}  // namespace lwv::cli
