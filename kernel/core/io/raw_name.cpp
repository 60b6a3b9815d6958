#include "core/io/raw_name.hpp"

#include <charconv>
#include <cstdint>
#include <limits>

namespace lwv::kernel {

namespace {

std::string_view stripSuffix(std::string_view s, std::string_view suffix) {
  if (s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix)
    return s.substr(0, s.size() - suffix.size());
  return s;
}

std::optional<std::uint32_t> parseAxis(std::string_view s) {
  if (s.empty() || s.size() > 10) return std::nullopt;
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  if (n > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
  return static_cast<std::uint32_t>(n);
}

std::optional<lwv::Dims> parseDimsToken(std::string_view token) {
  const auto first = token.find('x');
  if (first == std::string_view::npos) return std::nullopt;
  const auto second = token.find('x', first + 1);
  if (second == std::string_view::npos || token.find('x', second + 1) != std::string_view::npos)
    return std::nullopt;
  const auto x = parseAxis(token.substr(0, first));
  const auto y = parseAxis(token.substr(first + 1, second - first - 1));
  const auto z = parseAxis(token.substr(second + 1));
  if (!x || !y || !z) return std::nullopt;
  return lwv::Dims{*x, *y, *z};
}

}  // namespace

std::optional<lwv::ScalarType> parseScalarType(std::string_view name) {
  if (name == "uint8") return lwv::ScalarType::UInt8;
  if (name == "uint16") return lwv::ScalarType::UInt16;
  if (name == "int16") return lwv::ScalarType::Int16;
  if (name == "float32") return lwv::ScalarType::Float32;
  return std::nullopt;
}

RawNameInfo parseRawName(std::string_view fileName) {
  const auto slash = fileName.find_last_of('/');
  if (slash != std::string_view::npos) fileName = fileName.substr(slash + 1);
  std::string_view stem = stripSuffix(stripSuffix(fileName, ".gz"), ".raw");
  RawNameInfo info;
  while (!stem.empty()) {
    const auto cut = stem.find('_');
    const std::string_view token = stem.substr(0, cut);
    if (!info.dims) info.dims = parseDimsToken(token);
    if (!info.type) info.type = parseScalarType(token);
    if (cut == std::string_view::npos) break;
    stem = stem.substr(cut + 1);
  }
  return info;
}

}  // namespace lwv::kernel
