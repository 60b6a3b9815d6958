// lwv — the headless command line (contract: ../shared/CLI.md).
// Exit codes: 0 success, 1 bad input (one line on stderr naming the input and the reason),
// 2 bad usage.
#include <csignal>
#include <iostream>
#include <string>
#include <vector>
#include <new>

#include <spdlog/spdlog.h>

#include "commands/command.hpp"
#include "core/common/input_error.hpp"
#include "core/common/log.hpp"
#include "core/memory/large_allocations.hpp"
#include "core/memory/memory_guard.hpp"

namespace {

/// One line on stderr (escaped: messages quote file contents) and exit code 1.
int fail(const std::string& message) {
  std::cerr << "lwv: " << lwv::kernel::printableLine(message) << "\n";
  return 1;
}

/// "FILE: " for the subcommand's input (its first positional argument), for failures that do
/// not name one themselves (out of memory, an internal error), or "" for commands without one.
std::string inputOf(const CLI::App& subcommand) {
  for (const CLI::Option* option : subcommand.get_options())
    if (option->get_positional() && option->count() > 0) return option->results().front() + ": ";
  return "";
}

}  // namespace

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
      lwv::cli::addStyleCommand(app), lwv::cli::addBricksCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // Bad usage, in one line as every error: the (sub)command, the reason, where its usage is.
    std::string where = "lwv";
    for (const CLI::App* level = &app; !level->get_subcommands().empty();) {
      level = level->get_subcommands().front();
      where += " " + level->get_name();
    }
    std::cerr << where << ": " << e.what() << " (see " << where << " --help)\n";
    return 2;
  }
  lwv::kernel::logger()->set_level(verbose ? spdlog::level::debug : spdlog::level::warn);
  const lwv::cli::Command* parsed = nullptr;
  for (const auto& command : commands)
    if (command.subcommand->parsed()) parsed = &command;
  if (!parsed) return 2;
  try {  // a limit that is no size is a usage error, not a limit of 0 bytes
    lwv::kernel::memory::checkMemoryLimitSetting();
  } catch (const lwv::kernel::InputError& e) {
    std::cerr << "lwv: " << lwv::kernel::printableLine(e.what()) << "\n";
    return 2;
  }
  try {
    return parsed->run();
  } catch (const lwv::kernel::InputError& e) {
    return fail(e.what());
  } catch (const std::bad_alloc&) {
    return fail(inputOf(*parsed->subcommand) + "out of memory (it needs more than this process may allocate)");
  } catch (const std::exception& e) {  // an internal failure: still named by the input that caused it
    return fail(inputOf(*parsed->subcommand) + e.what());
  }
}
