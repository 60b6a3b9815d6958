// Runs a command line through the shell and captures exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "temp_dir.hpp"

namespace lwv::test {

struct CommandResult {
  int exitCode = -1;       ///< -1 if the process died by a signal
  int signal = 0;
  std::string out;
  std::string err;
};

inline CommandResult runCommand(const std::string& commandLine) {
  TempDir dir;
  const auto outFile = dir / "stdout", errFile = dir / "stderr";
  const std::string full = commandLine + " >" + outFile.string() + " 2>" + errFile.string() + " </dev/null";
  const int status = std::system(full.c_str());
  CommandResult r;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readFile(outFile);
  r.err = readFile(errFile);
  return r;
}

/// A path in single quotes, for a shell command line. (Appended, not "'" + ...: GCC 12 warns
/// falsely on that.)
inline std::string quoted(const std::filesystem::path& p) {
  std::string out(1, '\'');
  out += p.string();
  out += '\'';
  return out;
}

/// The lwv executable with arguments.
inline CommandResult runLwv(const std::string& arguments, const std::string& environment = "") {
  return runCommand(environment + (environment.empty() ? "" : " ") + "'" LWV_EXE "' " + arguments);
}

}  // namespace lwv::test
