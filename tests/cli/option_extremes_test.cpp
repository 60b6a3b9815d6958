// Issue 21: every numeric option of every subcommand, at its extremes. The options are read from
// each subcommand's --help (so a new option is tried without an edit here); each gets NaN, ±Inf,
// ±1e308, 0, −1 and past-64-bit integers, on a tiny bundle. Whatever the value: the exit code is
// 0, 1 or 2 and never a signal, NaN is never accepted, and a refused run leaves no output behind.
// A subcommand without a base command line below fails the test: add one.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <map>
#include <cctype>
#include <sstream>

#include "run_command.hpp"

using lwv::test::runCommand;
using lwv::test::quoted;
using lwv::test::runLwv;
using lwv::test::TempDir;
using lwv::test::writeFile;

namespace fs = std::filesystem;

namespace {

/// A subcommand's numeric option: its name and how many values it takes.
struct NumericOption {
  std::string name;
  int count = 1;
};

// (Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized in the sanitizer build.)
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool isName(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; }

std::vector<std::string> subcommandsOf(const std::string& path) {
  std::vector<std::string> out;
  bool inBlock = false;
  for (const auto& line : lines(runLwv(path + " --help").out)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      inBlock = true;
      continue;
    }
    if (!inBlock || line.size() < 3 || line.compare(0, 2, "  ") != 0 || line[2] == ' ') continue;
    std::size_t end = 2;
    while (end < line.size() && isName(line[end])) ++end;
    out.push_back(line.substr(2, end - 2));
  }
  return out;
}

/// "  -o,--out TEXT …", "  --width UINT:UINT in [1 - 16384]", "  --spacing FLOAT x 3": the numeric ones.
std::vector<NumericOption> numericOptionsOf(const std::string& path) {
  std::vector<NumericOption> out;
  for (const auto& line : lines(runLwv(path + " --help").out)) {
    std::istringstream words(line);
    std::string flags, type;
    if (!(words >> flags >> type)) continue;
    const auto dashes = flags.find("--");
    if (dashes == std::string::npos || flags[0] != '-') continue;
    const std::string name = flags.substr(dashes);
    const std::string base = type.substr(0, type.find(':'));
    if (base != "UINT" && base != "INT" && base != "FLOAT" && base != "NUMBER") continue;
    int count = 1;
    if (const auto x = line.find(" x ", line.find(type)); x != std::string::npos && x + 3 < line.size() && std::isdigit(static_cast<unsigned char>(line[x + 3])))
      count = std::stoi(line.substr(x + 3));
    out.push_back({name, count});
  }
  return out;
}

/// The arguments without which a subcommand refuses to start; OUT is replaced by a fresh folder's
/// file per run. The values chosen keep every run small.
std::map<std::string, std::string> baseCommandLines(const fs::path& volume, const fs::path& bundle, const fs::path& session,
                                                    const fs::path& tf) {
  const std::string v = quoted(volume), b = quoted(bundle);
  const std::string small = " --width 24 --height 18";
  return {
      {"plugins", ""},
      {"info", v},
      {"preprocess", v + " -o OUT/b.lwv"},
      {"topology", b},
      {"labels", b + " -o OUT/l.raw"},
      {"relabel", b + " --branches 3 -o OUT/r.lwv"},
      {"render", b + " -o OUT/r.png" + small},
      {"apply", b + " --session " + quoted(session) + " -o OUT/a.png" + small},
      {"histogram2d", b + " --space igm -o OUT/h.png"},
      {"gallery", b + " -o OUT/g" + small},
      {"style", "-o OUT/s.png --size 16"},
      {"bricks", b + " -o OUT/x.bricks"},
      {"bench topology", v + " --repeat 1"},
      {"bench render", b + small + " --frames 1 --tf " + quoted(tf)},
      {"bench inference", b + small + " --repeat 1"},
      {"bench susan", v + " --repeat 1"},
      {"bench bundle", v + " --repeat 1"},
      {"bench split", b + small + " --repeat 1"},
  };
}

/// The base command line with `option` set to `value` (replacing a value the base gives it).
std::string withOption(const std::string& base, const NumericOption& option, const std::string& value) {
  std::vector<std::string> words;
  std::istringstream in(base);
  for (std::string w; in >> w;) words.push_back(w);  // (the bases hold no quoted spaces)
  std::string args;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == option.name) {
      i += static_cast<std::size_t>(option.count);
      continue;
    }
    args += (args.empty() ? "" : " ") + words[i];
  }
  args += " " + option.name;
  for (int k = 0; k < option.count; ++k) args += " " + value;
  return args;
}

struct OptionRun {
  std::string args;
  std::string value;
  fs::path out;
  lwv::test::CommandResult result;
};

}  // namespace

TEST(CliOptionExtremes, EveryNumericOptionAtItsExtremesExitsZeroOneOrTwoAndNeverAcceptsNaN) {
  TempDir dir;
  std::string bytes;
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 12; ++x)
        bytes.push_back(static_cast<char>(static_cast<unsigned char>(
            std::lround(220 * std::exp(-((x - 4) * (x - 4) + (y - 5) * (y - 5) + (z - 5) * (z - 5)) / 6.0) + (x * 3 + y) % 5))));
  const fs::path volume = dir / "blob_12x10x10_uint8.raw", bundle = dir / "blob.lwv", session = dir / "s.json", tf = dir / "tf.json";
  writeFile(volume, bytes);
  writeFile(session, R"({"version":1,"operations":[]})");
  writeFile(tf, R"({"points":[[0,0,0,0,0],[1,1,1,1,0.5]]})");
  ASSERT_EQ(runLwv("preprocess " + quoted(volume) + " -o " + quoted(bundle)).exitCode, 0);
  const auto bases = baseCommandLines(volume, bundle, session, tf);

  std::vector<std::string> paths;
  for (const auto& s : subcommandsOf("")) {
    const auto nested = subcommandsOf(s);
    if (nested.empty()) paths.push_back(s);
    for (const auto& n : nested) paths.push_back(s + " " + n);
  }
  ASSERT_GE(paths.size(), 15u) << "the subcommands are read from lwv --help";
  const std::vector<std::string> values{"nan", "inf", "-inf", "1e308", "-1e308", "0", "-1", "4294967296", "18446744073709551616"};
  std::vector<OptionRun> runs;
  std::size_t options = 0;
  for (const auto& path : paths) {
    const auto base = bases.find(path);
    if (base == bases.end()) {
      ADD_FAILURE() << "no base command line for 'lwv " << path << "': add one so that its options are tried at their extremes";
      continue;
    }
    for (const auto& option : numericOptionsOf(path)) {
      ++options;
      for (const auto& value : values) {
        OptionRun r;
        r.out = dir / ("run" + std::to_string(runs.size()));
        r.value = value;
        std::string args = withOption(base->second, option, value);
        for (std::size_t at; (at = args.find("OUT")) != std::string::npos;) args.replace(at, 3, r.out.string());
        r.args = path + " " + args;
        runs.push_back(r);
      }
    }
  }
  ASSERT_GE(options, 60u) << "the numeric options are read from each --help";
  // Two at a time (the machines CI runs on have two cores).
  for (std::size_t i = 0; i < runs.size(); i += 2) {
    std::vector<std::future<void>> pending;
    for (std::size_t k = i; k < std::min(runs.size(), i + 2); ++k)
      pending.push_back(std::async(std::launch::async, [&r = runs[k]] {
        fs::create_directories(r.out);
        r.result = runCommand(std::string("timeout 60 '" LWV_EXE "' ") + r.args);
      }));
    for (auto& p : pending) p.get();
  }
  for (const auto& r : runs) {
    const int code = r.result.exitCode;
    EXPECT_EQ(r.result.signal, 0) << "lwv " << r.args;
    EXPECT_TRUE(code == 0 || code == 1 || code == 2) << "exit " << code << ": lwv " << r.args << "\n" << r.result.err;
    if (r.value == "nan") {
      EXPECT_NE(code, 0) << "NaN accepted: lwv " << r.args;
    }
    if (code != 0) {
      EXPECT_TRUE(fs::is_empty(r.out)) << "a refused run left output behind: lwv " << r.args;
      EXPECT_EQ(std::count(r.result.err.begin(), r.result.err.end(), '\n'), 1) << "one line: lwv " << r.args << "\n" << r.result.err;
    }
  }
}
