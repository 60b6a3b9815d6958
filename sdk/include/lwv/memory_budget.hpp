// lwv SDK — how much memory a large allocation may take, so that lwv refuses a volume it cannot
// hold with one line naming the need and the limit instead of being killed by the kernel's
// out-of-memory killer half-way through. Header-only: the kernel and plugins ask the same way.
//
// The budget is the smallest of what the system says is available (Linux: MemAvailable in
// /proc/meminfo, and the room left under the process's cgroup memory limit, v2 or v1). The
// environment variable LWV_MEMORY_LIMIT (bytes, or with a suffix K, M, G or T in powers of 1024:
// "512M", "2G") replaces the system's figures, so that tests can use small limits: it is taken
// as the memory available at every check, whatever the process already holds.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace lwv {

struct MemoryBudget {
  std::uint64_t bytes = std::numeric_limits<std::uint64_t>::max();  ///< available; max where nothing is known
  std::string source;  ///< where the figure comes from: "LWV_MEMORY_LIMIT", "MemAvailable", "cgroup memory.max"
  bool known() const { return bytes != std::numeric_limits<std::uint64_t>::max(); }
  bool fits(std::uint64_t need) const { return need <= bytes; }
};

namespace memory_detail {

/// "123", "64K", "512M", "2G", "1T" (optionally followed by "B" or "iB"); nullopt for anything else.
inline std::optional<std::uint64_t> parseSize(std::string_view text) {
  std::uint64_t value = 0;
  std::size_t i = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    if (value > (std::numeric_limits<std::uint64_t>::max() - 9) / 10) return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(text[i] - '0');
  }
  if (i == 0) return std::nullopt;
  std::string_view unit = text.substr(i);
  int shift = 0;
  if (!unit.empty()) {
    const std::string_view prefixes = "KMGT";
    const auto p = prefixes.find(unit.front());
    if (p != std::string_view::npos) shift = 10 * static_cast<int>(p + 1), unit.remove_prefix(1);
  }
  if (!(unit.empty() || unit == "B" || (shift > 0 && unit == "iB"))) return std::nullopt;
  if (shift > 0 && value > (std::numeric_limits<std::uint64_t>::max() >> shift)) return std::nullopt;
  return value << shift;
}

/// The first number in a small system file (a cgroup's memory.max says "max" for no limit).
inline std::optional<std::uint64_t> numberIn(const std::string& file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word)) return std::nullopt;
  return parseSize(word);
}

inline std::optional<std::uint64_t> memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return std::nullopt;
}

/// The room left under this process's cgroup limit: v2 (its own group, then the root of the
/// namespace, where containers see theirs), then v1.
inline std::optional<std::uint64_t> cgroupRoom() {
  std::string group;
  {
    std::ifstream in("/proc/self/cgroup");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("0::", 0) == 0) group = line.substr(3);
  }
  const std::string folders[] = {"/sys/fs/cgroup" + group, "/sys/fs/cgroup"};
  for (const auto& folder : folders) {
    const auto limit = numberIn(folder + "/memory.max");
    const auto used = numberIn(folder + "/memory.current");
    if (limit && used) return *limit > *used ? *limit - *used : 0;
  }
  const auto limit = numberIn("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  const auto used = numberIn("/sys/fs/cgroup/memory/memory.usage_in_bytes");
  if (limit && used && *limit < (std::uint64_t{1} << 60)) return *limit > *used ? *limit - *used : 0;  // v1 says "no limit" with a huge number
  return std::nullopt;
}

}  // namespace memory_detail

/// The environment's LWV_MEMORY_LIMIT: nullopt where it is unset, `valid` false where it is not a size.
struct MemoryLimitSetting {
  std::optional<std::uint64_t> bytes;
  bool valid = true;
  std::string text;
};
inline MemoryLimitSetting memoryLimitSetting() {
  MemoryLimitSetting s;
  const char* text = std::getenv("LWV_MEMORY_LIMIT");
  if (!text) return s;
  s.text = text;
  s.bytes = memory_detail::parseSize(s.text);
  s.valid = s.bytes.has_value();
  return s;
}

/// The memory a large allocation may take now. An invalid LWV_MEMORY_LIMIT counts as 0 bytes
/// (the CLI refuses it before any work; a plugin then refuses rather than guess).
inline MemoryBudget availableMemory() {
  MemoryBudget b;
  if (const auto setting = memoryLimitSetting(); !setting.text.empty()) {
    b.bytes = setting.bytes.value_or(0);
    b.source = "LWV_MEMORY_LIMIT";
    return b;
  }
  if (const auto available = memory_detail::memAvailable()) b.bytes = *available, b.source = "MemAvailable";
  if (const auto room = memory_detail::cgroupRoom(); room && *room < b.bytes) b.bytes = *room, b.source = "cgroup memory.max";
  return b;
}

/// "812 B", "64.0 KiB", "1.5 GiB": one decimal, binary units.
inline std::string describeBytes(std::uint64_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB"};
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 4) value /= 1024.0, ++unit;
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

/// The one line of a refusal: "not enough memory: WHAT needs N, M available (SOURCE)".
inline std::string memoryRefusal(std::string_view what, std::uint64_t need, const MemoryBudget& budget) {
  std::string line = "not enough memory: ";
  line += what;
  line += " needs ";
  line += describeBytes(need);
  line += ", ";
  line += describeBytes(budget.bytes);
  line += " available (";
  line += budget.source;
  line += ")";
  return line;
}

}  // namespace lwv
