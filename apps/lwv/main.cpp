// lwv — the headless command line (contract: ../shared/CLI.md).
// Exit codes: 0 success, 1 bad input (one line on stderr naming the input and the reason),
// 2 bad usage.
#include <csignal>
#include <iostream>
#include <vector>
#include <new>

#include <spdlog/spdlog.h>

#include "commands/command.hpp"
#include "common/input_error.hpp"
#include "common/log.hpp"
#include "memory/large_allocations.hpp"

int main(int argc, char** argv) {
  // Arrays of a volume's size go back to the system when freed (and, through this executable's
  // operator new, into huge pages when allocated): memory/large_allocations.hpp.
  lwv::kernel::memory::configureLargeAllocations();
  // An output whose reader went away (a FIFO, `| head`) fails its write with EPIPE and a message
  // instead of killing the process by signal.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"lwv: local WYSIWYG volume visualization (headless)", "lwv"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "Log debug messages on stderr");

  const std::vector<lwv::cli::Command> commands{
      lwv::cli::addPluginsCommand(app),  lwv::cli::addInfoCommand(app),   lwv::cli::addPreprocessCommand(app),
      lwv::cli::addTopologyCommand(app), lwv::cli::addLabelsCommand(app), lwv::cli::addRelabelCommand(app),
      lwv::cli::addRenderCommand(app),   lwv::cli::addApplyCommand(app),  lwv::cli::addBenchCommand(app),
      lwv::cli::addHistogram2dCommand(app), lwv::cli::addGalleryCommand(app),
      lwv::cli::addStyleCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  lwv::kernel::logger()->set_level(verbose ? spdlog::level::debug : spdlog::level::warn);
  try {
    for (const auto& command : commands)
      if (command.subcommand->parsed()) return command.run();
  } catch (const lwv::kernel::InputError& e) {
    std::cerr << "lwv: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "lwv: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "lwv: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
