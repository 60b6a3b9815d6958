// The simplification flags shared by preprocess and relabel.
#pragma once

#include <CLI/CLI.hpp>

#include "topology/simplification.hpp"

namespace lwv::cli {

struct SimplifyOptions {
  std::uint32_t branches = 128;
  double persistence = 0.0;
  std::string measure = "persistence";

  void addTo(CLI::App& command) {
    command.add_option("--branches", branches, "Keep this many branches (0: no simplification)")
        ->default_val(128)
        ->check(CLI::Range(0u, 65535u));
    command.add_option("--persistence", persistence, "Keep branches of at least this persistence (fraction of the range)")
        ->check(CLI::Range(0.0, 1.0));
    command.add_option("--measure", measure, "Importance of a branch: persistence or volume (voxel count)")
        ->check(CLI::IsMember({"persistence", "volume"}));
  }

  kernel::topology::SimplifyParams params() const {
    return {branches, persistence,
            measure == "volume" ? kernel::topology::Measure::Volume : kernel::topology::Measure::Persistence};
  }
};

}  // namespace lwv::cli
