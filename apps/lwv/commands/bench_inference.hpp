// The `lwv bench inference` subcommand, registered under `lwv bench`.
#pragma once

#include "commands/command.hpp"

namespace lwv::cli {

/// Returns a runner that yields −1 when `bench inference` was not the subcommand given.
Runner addBenchInference(CLI::App& bench);
/// The same for `bench susan`.
Runner addBenchSusan(CLI::App& bench);

}  // namespace lwv::cli
