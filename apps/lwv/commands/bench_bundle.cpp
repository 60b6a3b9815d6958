// lwv bench bundle (VOLUME [volume flags] | --generate N [--seed S]) [--repeat K] [--level L]
//                  [--threads T] [--dir DIR] [--json]
// Writing and reading a bundle in format 2 (raw, as before issue 28) and format 3 (per-voxel
// arrays by bricks, zstd): medians of K runs, sizes, bytes per voxel and seconds per G voxel.
// The volume is preprocessed once; --generate makes a synthetic n³ scan instead of reading one.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bench_bundle.hpp"
#include "bundle/bundle.hpp"
#include "commands/bench_timing.hpp"
#include "commands/synthetic_volume.hpp"
#include "commands/volume_options.hpp"
#include "core/common/input_error.hpp"
#include "topology/parallel.hpp"

namespace lwv::cli {

namespace {

namespace fs = std::filesystem;

struct FormatFigures {
  std::uint64_t bytes = 0;
  double writeSeconds = 0, readSeconds = 0;
};

FormatFigures measure(const kernel::Bundle& bundle, const fs::path& file, const kernel::BundleWriteOptions& options, int repeat) {
  std::vector<double> writes, reads;
  for (int run = 0; run < repeat; ++run) {
    auto start = std::chrono::steady_clock::now();
    kernel::writeBundle(bundle, file, options);
    writes.push_back(msSince(start) / 1000);
    start = std::chrono::steady_clock::now();
    const kernel::Bundle back = kernel::readBundle(file);
    reads.push_back(msSince(start) / 1000);
  }
  FormatFigures f;
  f.bytes = fs::file_size(file);
  f.writeSeconds = upperMedian(writes);
  f.readSeconds = upperMedian(reads);
  fs::remove(file);
  return f;
}

nlohmann::json jsonOf(const FormatFigures& f, std::uint64_t voxels) {
  const double gvoxels = static_cast<double>(voxels) / 1e9;
  return {{"bytes", f.bytes},
          {"bytes_per_voxel", static_cast<double>(f.bytes) / static_cast<double>(voxels)},
          {"write_seconds", f.writeSeconds},
          {"read_seconds", f.readSeconds},
          {"write_seconds_per_gvoxel", f.writeSeconds / gvoxels},
          {"read_seconds_per_gvoxel", f.readSeconds / gvoxels}};
}

}  // namespace

Runner addBenchBundle(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("bundle", "Writing and reading a bundle, raw (format 2) and compressed by bricks (format 3)");
  struct Options {
    std::string volume;
    std::uint32_t generate = 0, seed = 1;
    int repeat = 3, level = 1;
    unsigned threads = 16;
    std::string dir;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("VOLUME", o->volume, "A volume file (raw volumes named NAME_XxYxZ_TYPE.raw[.gz]), or none with --generate");
  cmd->add_option("--generate", o->generate, "Instead of a file: a synthetic N³ uint8 scan (upsampled smooth blobs)")
      ->check(CLI::Range(8, 2048));
  cmd->add_option("--seed", o->seed, "The synthetic scan's seed")->check(CLI::Range(0u, 1000000u));
  cmd->add_option("--repeat", o->repeat, "Runs (medians reported)")->check(CLI::Range(1, 100));
  cmd->add_option("--level", o->level, "zstd's compression level of format 3 (negative: its fast levels)")->check(CLI::Range(-7, 19));
  cmd->add_option("--threads", o->threads, "At most this many threads (default 16; never more than the cores)")->check(CLI::Range(1, 16));
  cmd->add_option("--dir", o->dir, "Where the bundles are written (default: the temporary folder)");
  cmd->add_flag("--json", o->json, "One JSON document on stdout");
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    if (o->volume.empty() == (o->generate == 0)) {
      std::cerr << "lwv bench bundle: give a VOLUME or --generate N, not both (see lwv bench bundle --help)\n";
      return 2;
    }
    kernel::topology::topologyThreadLimit() = o->threads;
    VolumeOptions file;
    file.path = o->volume;
    kernel::Volume volume = o->generate ? syntheticVolume(o->generate, o->seed) : file.read();
    const std::string name = o->generate ? "synthetic " + std::to_string(o->generate) + "^3 (seed " + std::to_string(o->seed) + ")"
                                         : o->volume;
    const std::uint64_t voxels = volume.size();
    const lwv::Dims dims = volume.dims;
    const auto start = std::chrono::steady_clock::now();
    const kernel::Bundle bundle = kernel::makeBundle(std::move(volume), name, {});
    const double preprocess = msSince(start) / 1000;
    const fs::path dir = o->dir.empty() ? fs::temp_directory_path() : fs::path(o->dir);
    const fs::path target = dir / ("lwv-bench-bundle-" + std::to_string(getpid()) + ".lwv");
    kernel::BundleWriteOptions raw, compact;
    raw.version = 2;
    compact.level = o->level;
    compact.threads = o->threads;
    const FormatFigures before = measure(bundle, target, raw, o->repeat);
    const FormatFigures after = measure(bundle, target, compact, o->repeat);
    const nlohmann::json out{{"volume", name},
                             {"dims", dims},
                             {"voxels", voxels},
                             {"threads", kernel::topology::topologyThreads()},
                             {"level", o->level},
                             {"repeat", o->repeat},
                             {"preprocess_seconds", preprocess},
                             {"format_2", jsonOf(before, voxels)},
                             {"format_3", jsonOf(after, voxels)},
                             {"size_ratio", static_cast<double>(before.bytes) / static_cast<double>(after.bytes)}};
    std::cout << (o->json ? out.dump() : out.dump(2)) << "\n";
    return 0;
  };
}

}  // namespace lwv::cli
