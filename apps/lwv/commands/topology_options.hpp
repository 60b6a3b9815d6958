// The simplification flags shared by preprocess and relabel.
#pragma once

#include <CLI/CLI.hpp>

#include "commands/number_options.hpp"
#include "topology/simplification.hpp"

namespace lwv::cli {

struct SimplifyOptions {
  std::uint32_t branches = 128;
  double persistence = 0.0;
  std::string measure = "hypervolume";

  void addTo(CLI::App& command) {
    command.add_option("--branches", branches, "Keep this many branches (0: no simplification)")
        ->default_val(128)
        ->check(CLI::Range(0u, 65535u));
    command.add_option("--persistence", persistence, "Keep branches of at least this persistence (fraction of the range)")
        ->check(within(kernel::ranges::kPersistence));
    command.add_option("--measure", measure,
                       "Importance of a branch's subtree: hypervolume (the integral of value above the saddle; the "
                       "default), volume (voxels that stand out of the noise) or persistence")
        ->check(CLI::IsMember({"persistence", "volume", "hypervolume"}));
  }

  /// The preprocessing-only flags: how ties are broken and how deep a plateau blob must be.
  void addPreprocessTo(CLI::App& command) {
    command.add_option("--ties", ties, "Order of equal values: geometry (by depth inside the plateau) or index")
        ->check(CLI::IsMember({"geometry", "index"}));
    command.add_option("--noise-sigmas", noiseSigmas,
                       "The noise floor in noise levels: a branch counts if its persistence exceeds it, a voxel "
                       "counts towards volume if it stands out of it (0: any)")
        ->check(within(kernel::ranges::kNoiseSigmas));
    command.add_option("--min-blob-depth", minBlobDepth,
                       "A plateau blob is a branch of its own if this many voxels deeper than its neck")
        ->check(within(kernel::ranges::kMinBlobDepth));
  }

  kernel::topology::SimplifyParams params() const {
    kernel::topology::SimplifyParams p{branches, persistence, kernel::topology::Measure::Hypervolume, minBlobDepth, noiseSigmas};
    kernel::topology::measureNamed(measure, p.measure);
    return p;
  }
  kernel::topology::Ties tieOrder() const {
    return ties == "index" ? kernel::topology::Ties::Index : kernel::topology::Ties::Geometry;
  }

  double noiseSigmas = 3.0;
  std::string ties = "geometry";
  double minBlobDepth = 2.0;
};

}  // namespace lwv::cli
