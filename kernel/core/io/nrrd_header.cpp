#include "core/io/nrrd_header.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "core/common/input_error.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::optional<double> toDouble(std::string_view s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::int64_t> toInt(std::string_view s) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<lwv::ScalarType> nrrdType(const std::string& t) {
  static const std::map<std::string, lwv::ScalarType> names{
      {"uchar", lwv::ScalarType::UInt8},        {"unsigned char", lwv::ScalarType::UInt8},
      {"uint8", lwv::ScalarType::UInt8},        {"uint8_t", lwv::ScalarType::UInt8},
      {"short", lwv::ScalarType::Int16},        {"short int", lwv::ScalarType::Int16},
      {"signed short", lwv::ScalarType::Int16}, {"signed short int", lwv::ScalarType::Int16},
      {"int16", lwv::ScalarType::Int16},        {"int16_t", lwv::ScalarType::Int16},
      {"ushort", lwv::ScalarType::UInt16},      {"unsigned short", lwv::ScalarType::UInt16},
      {"unsigned short int", lwv::ScalarType::UInt16}, {"uint16", lwv::ScalarType::UInt16},
      {"uint16_t", lwv::ScalarType::UInt16},    {"float", lwv::ScalarType::Float32}};
  const auto it = names.find(t);
  return it == names.end() ? std::nullopt : std::optional{it->second};
}

using Vectors = std::array<std::array<double, 3>, 3>;

// "(1,0,0) (0,1,0) (0,0,1)" → the three vectors (missing components 0); "none" is not allowed
// for a spatial axis.
std::optional<Vectors> directionVectors(std::string_view value) {
  Vectors vectors{};
  int axis = 0;
  std::size_t i = 0;
  while (axis < 3) {
    const auto open = value.find('(', i);
    if (open == std::string_view::npos) return std::nullopt;
    const auto close = value.find(')', open);
    if (close == std::string_view::npos) return std::nullopt;
    std::string_view inner = value.substr(open + 1, close - open - 1);
    int count = 0;
    while (!inner.empty()) {
      const auto comma = inner.find(',');
      const auto c = toDouble(trim(inner.substr(0, comma)));
      if (!c || count == 3) return std::nullopt;
      vectors[axis][count++] = *c;
      if (comma == std::string_view::npos) break;
      inner.remove_prefix(comma + 1);
    }
    if (count < 1) return std::nullopt;
    ++axis;
    i = close + 1;
  }
  return vectors;
}

double lengthOf(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/// The signs that turn a vector of the patient space `space` names into LPS; nullopt for a space
/// that names no patient axes (scanner-xyz, 3D-right-handed, …).
std::optional<std::array<double, 3>> toLps(const std::string& space) {
  static const std::map<std::string, std::array<double, 3>> spaces{
      {"right-anterior-superior", {-1, -1, 1}}, {"ras", {-1, -1, 1}},
      {"left-anterior-superior", {1, -1, 1}},   {"las", {1, -1, 1}},
      {"left-posterior-superior", {1, 1, 1}},   {"lps", {1, 1, 1}}};
  const auto it = spaces.find(space);
  return it == spaces.end() ? std::nullopt : std::optional{it->second};
}

/// "space origin: (x,y,z)"; the origin of the grid where absent.
std::optional<std::array<double, 3>> originOf(const std::string* value) {
  if (!value) return std::array<double, 3>{0, 0, 0};
  const auto open = value->find('('), close = value->find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  std::array<double, 3> origin{};
  std::string_view inner = std::string_view(*value).substr(open + 1, close - open - 1);
  for (int count = 0; count < 3; ++count) {
    const auto comma = inner.find(',');
    if ((comma == std::string_view::npos) != (count == 2)) return std::nullopt;  // exactly three
    const auto c = toDouble(trim(inner.substr(0, comma)));
    if (!c) return std::nullopt;
    origin[count] = *c;
    if (comma != std::string_view::npos) inner.remove_prefix(comma + 1);
  }
  return origin;
}

struct Fields {
  std::map<std::string, std::string> values;  // lower-case field name → value
  std::size_t headerBytes = 0;
  bool terminated = false;
};

Fields splitFields(std::string_view text, const std::string& what) {
  if (text.size() < 8 || text.substr(0, 4) != "NRRD" ||
      !std::all_of(text.begin() + 4, text.begin() + 8, [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    throw InputError(what, "not an NRRD file (no NRRD000X magic)");
  Fields f;
  std::size_t pos = text.find('\n');
  if (pos == std::string_view::npos) throw InputError(what, "NRRD header has no line end");
  ++pos;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    const bool last = end == std::string_view::npos;
    if (last) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = last ? end : end + 1;
    if (line.empty()) {
      f.headerBytes = pos;
      f.terminated = true;
      return f;
    }
    if (line.front() == '#') continue;
    if (line.find(":=") != std::string_view::npos) continue;  // key/value pairs: not needed
    const auto colon = line.find(": ");
    if (colon == std::string_view::npos)
      throw InputError(what, "malformed NRRD header line '" + std::string(line.substr(0, 60)) + "'");
    f.values[lower(trim(line.substr(0, colon)))] = std::string(trim(line.substr(colon + 2)));
  }
  f.headerBytes = text.size();
  return f;
}

const std::string& required(const Fields& f, const std::string& key, const std::string& what) {
  const auto it = f.values.find(key);
  if (it == f.values.end()) throw InputError(what, "NRRD header lacks the '" + key + "' field");
  return it->second;
}

const std::string* optionalField(const Fields& f, const std::string& key) {
  const auto it = f.values.find(key);
  return it == f.values.end() ? nullptr : &it->second;
}

void parseSizes(const Fields& f, NrrdHeader& h, const std::string& what) {
  const auto dimension = toInt(required(f, "dimension", what));
  if (!dimension || *dimension != 3)
    throw InputError(what, "NRRD dimension must be 3 (lwv reads scalar 3-D volumes)");
  const auto sizes = words(required(f, "sizes", what));
  if (sizes.size() != 3) throw InputError(what, "NRRD 'sizes' must list 3 numbers");
  for (int a = 0; a < 3; ++a) {
    const auto n = toInt(sizes[a]);
    if (!n || *n <= 0 || *n > std::numeric_limits<std::int32_t>::max())
      throw InputError(what, "NRRD size '" + std::string(sizes[a]) + "' is not a valid dimension");
    h.dims[a] = static_cast<std::uint32_t>(*n);
  }
  checkedVoxelCount(h.dims, what);
}

void parseSpacing(const Fields& f, NrrdHeader& h, const std::string& what) {
  if (const auto* s = optionalField(f, "spacings")) {
    const auto w = words(*s);
    if (w.size() != 3) throw InputError(what, "NRRD 'spacings' must list 3 numbers");
    for (int a = 0; a < 3; ++a) {
      const auto v = toDouble(w[a]);
      if (!v) throw InputError(what, "NRRD spacing '" + std::string(w[a]) + "' is not a number");
      h.spacing[a] = *v;
    }
  } else if (const auto* d = optionalField(f, "space directions")) {
    const auto vectors = directionVectors(*d);
    if (!vectors) throw InputError(what, "malformed NRRD 'space directions'");
    for (int a = 0; a < 3; ++a) h.spacing[a] = lengthOf((*vectors)[a]);
  }
  checkSpacing(h.spacing, what);
}

/// The patient orientation, where the header gives one: an orientation the header only hints
/// at (no space, an unknown one, sheared axes) is left out, never guessed, and never refuses
/// the voxels, which read as before.
void parseOrientation(const Fields& f, NrrdHeader& h) {
  const std::string* space = optionalField(f, "space");
  const std::string* directions = optionalField(f, "space directions");
  if (!space || !directions) return;
  const auto signs = toLps(lower(*space));
  const auto vectors = directionVectors(*directions);
  const auto origin = originOf(optionalField(f, "space origin"));
  if (!signs || !vectors || !origin) return;
  Orientation o;
  for (int a = 0; a < 3; ++a) {
    const double length = lengthOf((*vectors)[a]);
    if (!(length > 0.0) || !std::isfinite(length)) return;
    for (int r = 0; r < 3; ++r) o.direction[3 * a + r] = (*signs)[r] * (*vectors)[a][r] / length;
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      double d = 0;
      for (int r = 0; r < 3; ++r) d += o.direction[3 * a + r] * o.direction[3 * b + r];
      if (std::abs(d) > 1e-4) return;  // sheared: no patient axes to show the patient by
    }
  for (int r = 0; r < 3; ++r) o.origin[r] = (*signs)[r] * (*origin)[r];
  for (double x : o.origin)
    if (!std::isfinite(x)) return;
  o.patient = true;
  h.orientation = o;
}

void parseEncoding(const Fields& f, NrrdHeader& h, const std::string& what) {
  const std::string enc = lower(required(f, "encoding", what));
  if (enc == "raw") h.encoding = NrrdEncoding::Raw;
  else if (enc == "gzip" || enc == "gz") h.encoding = NrrdEncoding::Gzip;
  else throw InputError(what, "unsupported NRRD encoding '" + enc + "' (lwv reads raw and gzip)");
  if (const auto* e = optionalField(f, "endian")) {
    const std::string endian = lower(*e);
    if (endian != "little" && endian != "big") throw InputError(what, "NRRD endian must be little or big");
    h.bigEndian = endian == "big";
  } else if (lwv::bytesPerVoxel(h.type) > 1) {
    throw InputError(what, "NRRD header lacks 'endian' for a multi-byte type");
  }
}

void parseSkips(const Fields& f, NrrdHeader& h, const std::string& what) {
  for (const auto& [key, target] : {std::pair{"line skip", &h.lineSkip}, std::pair{"byte skip", &h.byteSkip}}) {
    const std::string* v = optionalField(f, key);
    if (!v) v = optionalField(f, std::string(key).erase(4, 1));  // "lineskip", "byteskip"
    if (!v) continue;
    const auto n = toInt(*v);
    if (!n || *n < -1 || (*n == -1 && target == &h.lineSkip))
      throw InputError(what, std::string("NRRD '") + key + "' is not valid");
    *target = *n;
  }
  if (h.byteSkip == -1 && h.encoding != NrrdEncoding::Raw)
    throw InputError(what, "NRRD 'byte skip: -1' is only supported with raw encoding");
}

}  // namespace

NrrdHeader parseNrrdHeader(std::string_view text, const std::string& what) {
  const Fields f = splitFields(text, what);
  NrrdHeader h;
  h.headerBytes = f.headerBytes;
  h.terminated = f.terminated;
  const auto type = nrrdType(lower(required(f, "type", what)));
  if (!type)
    throw InputError(what, "unsupported NRRD type '" + required(f, "type", what) +
                               "' (lwv reads uint8, uint16, int16, float32)");
  h.type = *type;
  parseSizes(f, h, what);
  parseSpacing(f, h, what);
  parseOrientation(f, h);
  parseEncoding(f, h, what);
  parseSkips(f, h, what);
  const std::string* file = optionalField(f, "data file");
  if (!file) file = optionalField(f, "datafile");
  if (file) {
    if (file->rfind("LIST", 0) == 0 || words(*file).size() > 1)
      throw InputError(what, "NRRD multi-file data ('" + *file + "') is not supported");
    h.dataFile = *file;
  }
  return h;
}

}  // namespace lwv::kernel
