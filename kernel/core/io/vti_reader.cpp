#include "core/io/vti_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <type_traits>
#include <map>
#include <optional>
#include <sstream>

#include <expat.h>
#include <zlib.h>

#include "core/common/input_error.hpp"
#include "core/io/gzip.hpp"
#include "core/io/real_values.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace {

namespace fs = std::filesystem;

/// The XML part of a file with appended data lies before <AppendedData>; files with inline data
/// are XML throughout and read whole, up to this size.
constexpr std::uint64_t kMaxXmlBytes = std::uint64_t{1} << 32;
constexpr std::uint64_t kHeadBytes = std::uint64_t{64} << 20;

using Attributes = std::map<std::string, std::string>;

struct VtiDocument {
  Attributes file, image, piece, appended;
  int pieces = 0;
  std::string scalarsName;          ///< PointData's Scalars attribute
  std::vector<Attributes> arrays;   ///< PointData's DataArrays
  std::vector<std::string> inlineText;  ///< their character data
  bool inPointData = false, inArray = false;
};

void XMLCALL onStart(void* user, const XML_Char* name, const XML_Char** attributes) {
  auto& d = *static_cast<VtiDocument*>(user);
  Attributes a;
  for (int i = 0; attributes[i]; i += 2) a[attributes[i]] = attributes[i + 1];
  const std::string element = name;
  if (element == "VTKFile") d.file = a;
  else if (element == "ImageData") d.image = a;
  else if (element == "Piece") d.piece = a, ++d.pieces;
  else if (element == "AppendedData") d.appended = a;
  else if (element == "PointData") d.inPointData = true, d.scalarsName = a.count("Scalars") ? a["Scalars"] : "";
  else if (element == "DataArray" && d.inPointData) {
    d.arrays.push_back(a);
    d.inlineText.emplace_back();
    d.inArray = true;
  }
}

void XMLCALL onEnd(void* user, const XML_Char* name) {
  auto& d = *static_cast<VtiDocument*>(user);
  const std::string element = name;
  if (element == "PointData") d.inPointData = false;
  if (element == "DataArray") d.inArray = false;
}

void XMLCALL onText(void* user, const XML_Char* text, int length) {
  auto& d = *static_cast<VtiDocument*>(user);
  if (d.inArray && d.inPointData && !d.inlineText.empty())
    d.inlineText.back().append(text, static_cast<std::size_t>(length));
}

std::string readRange(const fs::path& file, std::uint64_t offset, std::uint64_t count, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count)
    throw InputError(what, "truncated: the appended data end before the array's");
  return bytes;
}

/// The parsed XML, and where appended data start (after the '_' that opens them), if any.
struct ParsedFile {
  VtiDocument doc;
  std::optional<std::uint64_t> appendedStart;
  std::string text;  ///< the whole file when its data are inline; else its XML part
};

ParsedFile parse(const fs::path& file, std::uint64_t size, const std::string& what) {
  ParsedFile p;
  std::string head = readRange(file, 0, std::min(size, kHeadBytes), what);
  std::string xml;
  const auto appended = head.find("<AppendedData");
  if (appended != std::string::npos) {
    const auto tagEnd = head.find('>', appended);
    const auto underscore = tagEnd == std::string::npos ? tagEnd : head.find('_', tagEnd);
    if (underscore == std::string::npos) throw InputError(what, "AppendedData without its '_' marker");
    p.appendedStart = underscore + 1;
    // The XML before the binary data, closed by hand: expat never sees the bytes after '_'.
    xml = head.substr(0, tagEnd + 1) + "</AppendedData></VTKFile>";
  } else {
    if (size > kMaxXmlBytes) throw InputError(what, "inline XML data larger than 4 GiB");
    xml = size <= kHeadBytes ? std::move(head) : readRange(file, 0, size, what);
  }
  std::unique_ptr<std::remove_pointer_t<XML_Parser>, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr),
                                                                                       &XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  XML_SetUserData(parser.get(), &p.doc);
  XML_SetElementHandler(parser.get(), onStart, onEnd);
  XML_SetCharacterDataHandler(parser.get(), onText);
  for (std::size_t at = 0; at < xml.size() || at == 0; at += 1 << 30) {
    const auto chunk = static_cast<int>(std::min<std::size_t>(xml.size() - at, 1 << 30));
    const bool last = at + static_cast<std::size_t>(chunk) >= xml.size();
    if (XML_Parse(parser.get(), xml.data() + at, chunk, last) == XML_STATUS_ERROR)
      throw InputError(what, std::string("not well-formed XML: ") + XML_ErrorString(XML_GetErrorCode(parser.get())) +
                                 " at line " + std::to_string(XML_GetCurrentLineNumber(parser.get())));
    if (last) break;
  }
  if (!p.appendedStart) p.text = std::move(xml);
  return p;
}

template <std::size_t N>
std::array<double, N> numbersOf(const Attributes& a, const std::string& key, std::array<double, N> fallback,
                                const std::string& what) {
  const auto it = a.find(key);
  if (it == a.end()) return fallback;
  std::istringstream in(it->second);
  std::array<double, N> out{};
  for (double& x : out)
    if (!(in >> x) || !std::isfinite(x)) throw InputError(what, "ImageData " + key + " needs " + std::to_string(N) + " finite numbers");
  return out;
}

std::optional<StoredType> storedTypeOf(const std::string& type) {
  static const std::map<std::string, StoredType> kTypes{
      {"Int8", StoredType::Int8},     {"UInt8", StoredType::UInt8},     {"Int16", StoredType::Int16},
      {"UInt16", StoredType::UInt16}, {"Int32", StoredType::Int32},     {"UInt32", StoredType::UInt32},
      {"Int64", StoredType::Int64},   {"UInt64", StoredType::UInt64},   {"Float32", StoredType::Float32},
      {"Float64", StoredType::Float64}, {"Char", StoredType::Int8},     {"UnsignedChar", StoredType::UInt8},
      {"Short", StoredType::Int16},   {"UnsignedShort", StoredType::UInt16}, {"Float", StoredType::Float32},
      {"Double", StoredType::Float64}};
  const auto it = kTypes.find(type);
  return it == kTypes.end() ? std::nullopt : std::optional(it->second);
}

std::string attribute(const Attributes& a, const std::string& key, const std::string& fallback = "") {
  const auto it = a.find(key);
  return it == a.end() ? fallback : it->second;
}

/// RFC 4648 base64, whitespace skipped; stops at the first '=' run (the end of one stream).
/// `consumed` tells how many characters of `text` from `at` were used.
std::string decodeBase64(std::string_view text, std::size_t maxBytes, std::size_t& consumed, const std::string& what) {
  static const auto kValues = [] {
    std::array<int, 256> v{};
    v.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(alphabet[i])] = i;
    return v;
  }();
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < maxBytes; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) continue;
    if (c == '=') {
      while (i < text.size() && (text[i] == '=' || std::isspace(static_cast<unsigned char>(text[i])))) ++i;
      break;
    }
    const int v = kValues[c];
    if (v < 0) throw InputError(what, "invalid base64 data");
    bits = (bits << 6) | static_cast<std::uint32_t>(v);
    if (++count == 4) {
      out.push_back(static_cast<char>(bits >> 16));
      out.push_back(static_cast<char>((bits >> 8) & 0xff));
      out.push_back(static_cast<char>(bits & 0xff));
      bits = 0;
      count = 0;
    }
  }
  if (count == 2) out.push_back(static_cast<char>(bits >> 4));
  if (count == 3) out.push_back(static_cast<char>(bits >> 10)), out.push_back(static_cast<char>((bits >> 2) & 0xff));
  consumed = i;
  return out;
}

/// How the binary data of the array are framed.
struct Framing {
  std::size_t headerWord = 4;   ///< header_type UInt32 (4) or UInt64 (8)
  bool bigEndian = false;
  bool zlib = false;
};

std::uint64_t word(const std::string& bytes, std::size_t index, const Framing& f, const std::string& what) {
  if ((index + 1) * f.headerWord > bytes.size()) throw InputError(what, "truncated block header");
  std::uint64_t v = 0;
  for (std::size_t b = 0; b < f.headerWord; ++b) {
    const auto byte = static_cast<unsigned char>(bytes[index * f.headerWord + (f.bigEndian ? f.headerWord - 1 - b : b)]);
    v |= std::uint64_t{byte} << (8 * b);
  }
  return v;
}

/// Where the array's encoded bytes come from: a window of raw file bytes, or base64 text.
struct Source {
  virtual ~Source() = default;
  /// The next `count` decoded bytes (a base64 source decodes one stream per call when `stream`).
  virtual std::string take(std::uint64_t count, bool stream) = 0;
};

struct RawFileSource : Source {
  fs::path file;
  std::uint64_t at = 0, size = 0;
  std::string what;
  std::string take(std::uint64_t count, bool) override {
    if (count > size || at > size - count) throw InputError(what, "truncated: the appended data end before the array's");
    std::string bytes = readRange(file, at, count, what);
    at += count;
    return bytes;
  }
};

struct Base64Source : Source {
  std::string_view text;
  std::size_t at = 0;
  std::string what;
  std::string pending;  ///< decoded bytes of the current stream not yet taken
  std::string take(std::uint64_t count, bool stream) override {
    if (stream) {  // a new base64 stream (VTK pads the header and the blocks separately)
      std::size_t used = 0;
      pending = decodeBase64(text.substr(std::min(at, text.size())), count, used, what);
      at += used;
    } else if (pending.size() < count) {
      std::size_t used = 0;
      pending += decodeBase64(text.substr(std::min(at, text.size())), count - pending.size(), used, what);
      at += used;
    }
    if (pending.size() < count) throw InputError(what, "truncated base64 data");
    std::string out = pending.substr(0, count);
    pending.erase(0, count);
    return out;
  }
};

std::string inflateBlock(const std::string& compressed, std::uint64_t expected, const std::string& what) {
  std::string out(expected, '\0');
  auto length = static_cast<uLongf>(expected);
  if (uncompress(reinterpret_cast<Bytef*>(out.data()), &length, reinterpret_cast<const Bytef*>(compressed.data()),
                 static_cast<uLong>(compressed.size())) != Z_OK ||
      length != expected)
    throw InputError(what, "corrupt compressed block");
  return out;
}

/// The array's bytes, `expected` of them, from its block header and blocks.
std::string decodeBinary(Source& source, const Framing& f, std::uint64_t expected, std::uint64_t fileBytes,
                         bool base64Streams, const std::string& what) {
  if (!f.zlib) {
    const std::string header = source.take(f.headerWord, true);
    const std::uint64_t size = word(header, 0, f, what);
    if (size != expected)
      throw InputError(what, "the array holds " + std::to_string(size) + " bytes, its extent needs " + std::to_string(expected));
    return source.take(expected, false);
  }
  const std::string first = source.take(3 * f.headerWord, true);
  const std::uint64_t blocks = word(first, 0, f, what), blockSize = word(first, 1, f, what),
                      lastSize = word(first, 2, f, what);
  const std::uint64_t full = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize == 0 ? blockSize : lastSize);
  if (blocks > fileBytes || blocks > (expected / std::max<std::uint64_t>(blockSize, 1)) + 2 || full != expected)
    throw InputError(what, "compressed blocks hold " + std::to_string(full) + " bytes, the extent needs " +
                               std::to_string(expected));
  const std::string sizes = source.take(blocks * f.headerWord, false);  // the rest of the header's stream
  std::string out;
  out.reserve(expected);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t compressed = word(sizes, b, f, what);
    if (compressed > fileBytes) throw InputError(what, "a compressed block is larger than the file");
    const std::uint64_t size = b + 1 == blocks && lastSize != 0 ? lastSize : blockSize;
    checkInflatable(compressed, size, what);
    out += inflateBlock(source.take(compressed, base64Streams && b == 0), size, what);
  }
  return out;
}

template <typename T>
void putValue(char* at, double x) {
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest()), hi = static_cast<double>(std::numeric_limits<T>::max());
  const T v = std::is_integral_v<T> ? static_cast<T>(std::clamp(std::round(x), lo, hi)) : static_cast<T>(std::clamp(x, lo, hi));
  std::memcpy(at, &v, sizeof v);
}

std::string decodeAscii(const std::string& text, StoredType type, std::uint64_t voxels, const std::string& what) {
  std::istringstream in(text);
  const std::size_t width = bytesPerValue(type);
  std::string out(voxels * width, '\0');
  for (std::uint64_t i = 0; i < voxels; ++i) {
    double x = 0;
    if (!(in >> x) || !std::isfinite(x))
      throw InputError(what, "ascii data: fewer finite values than the extent's " + std::to_string(voxels));
    char* p = out.data() + i * width;
    switch (type) {
      case StoredType::Int8: putValue<std::int8_t>(p, x); break;
      case StoredType::UInt8: putValue<std::uint8_t>(p, x); break;
      case StoredType::Int16: putValue<std::int16_t>(p, x); break;
      case StoredType::UInt16: putValue<std::uint16_t>(p, x); break;
      case StoredType::Int32: putValue<std::int32_t>(p, x); break;
      case StoredType::UInt32: putValue<std::uint32_t>(p, x); break;
      case StoredType::Int64: putValue<std::int64_t>(p, std::clamp(x, -9.2e18, 9.2e18)); break;
      case StoredType::UInt64: putValue<std::uint64_t>(p, std::clamp(x, 0.0, 1.8e19)); break;
      case StoredType::Float32: putValue<float>(p, x); break;
      case StoredType::Float64: putValue<double>(p, x); break;
    }
  }
  return out;
}

void swapToHost(std::string& bytes, std::size_t width) {
  if (width < 2) return;
  for (std::size_t i = 0; i + width <= bytes.size(); i += width) std::reverse(bytes.begin() + static_cast<std::ptrdiff_t>(i), bytes.begin() + static_cast<std::ptrdiff_t>(i + width));
}

}  // namespace

Volume readVti(const fs::path& file, const VolumeReadOptions&, const std::string& what) {
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec) throw InputError(what, "cannot read: " + ec.message());
  ParsedFile p = parse(file, size, what);
  const VtiDocument& d = p.doc;
  if (attribute(d.file, "type") != "ImageData")
    throw InputError(what, "VTKFile type '" + attribute(d.file, "type") + "': lwv reads ImageData");
  if (d.pieces != 1) throw InputError(what, std::to_string(d.pieces) + " pieces: lwv reads image data of one piece");
  const auto extent = numbersOf<6>(d.image, "WholeExtent", {0, -1, 0, -1, 0, -1}, what);
  if (attribute(d.piece, "Extent") != "" && numbersOf<6>(d.piece, "Extent", extent, what) != extent)
    throw InputError(what, "the piece's Extent is not the WholeExtent");
  lwv::Dims dims{};
  for (int a = 0; a < 3; ++a) {
    const double n = extent[2 * a + 1] - extent[2 * a] + 1;
    if (!(n >= 1 && n < 2147483648.0) || std::floor(n) != n) throw InputError(what, "WholeExtent gives no grid");
    dims[a] = static_cast<std::uint32_t>(n);
  }
  const std::uint64_t voxels = checkedVoxelCount(dims, what);

  std::size_t chosen = d.arrays.size();
  for (std::size_t i = 0; i < d.arrays.size() && chosen == d.arrays.size(); ++i)
    if (d.scalarsName.empty() || attribute(d.arrays[i], "Name") == d.scalarsName) chosen = i;
  if (chosen == d.arrays.size()) throw InputError(what, "no point data scalars");
  const Attributes& array = d.arrays[chosen];
  const auto type = storedTypeOf(attribute(array, "type"));
  if (!type) throw InputError(what, "unsupported DataArray type '" + attribute(array, "type") + "'");
  if (attribute(array, "NumberOfComponents", "1") != "1")
    throw InputError(what, attribute(array, "NumberOfComponents") + " components per point: lwv reads scalar volumes");
  const std::uint64_t expected = voxels * bytesPerValue(*type);

  Framing framing;
  framing.headerWord = attribute(d.file, "header_type", "UInt32") == "UInt64" ? 8 : 4;
  framing.bigEndian = attribute(d.file, "byte_order", "LittleEndian") == "BigEndian";
  const std::string compressor = attribute(d.file, "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw InputError(what, "compressor " + compressor + " is not supported (lwv reads vtkZLibDataCompressor)");
  framing.zlib = !compressor.empty();

  const std::string format = attribute(array, "format", "ascii");
  memory::ensureFits(what, "reading the voxels", expected);
  std::string bytes;
  if (format == "ascii") {
    bytes = decodeAscii(d.inlineText[chosen], *type, voxels, what);
  } else if (format == "binary") {
    Base64Source source;
    source.text = d.inlineText[chosen];
    source.what = what;
    if (!framing.zlib && source.text.size() / 4 * 3 < expected) throw InputError(what, "truncated base64 data");
    bytes = decodeBinary(source, framing, expected, size, true, what);
  } else if (format == "appended") {
    if (!p.appendedStart) throw InputError(what, "an appended array but no AppendedData");
    std::uint64_t offset = 0;
    try {
      offset = std::stoull(attribute(array, "offset", "0"));
    } catch (const std::exception&) {
      throw InputError(what, "DataArray offset is not a number");
    }
    if (attribute(d.appended, "encoding", "raw") == "base64") {
      std::string text = readRange(file, *p.appendedStart, size - *p.appendedStart, what);
      Base64Source source;
      source.text = text;
      source.at = static_cast<std::size_t>(std::min<std::uint64_t>(offset, text.size()));
      source.what = what;
      bytes = decodeBinary(source, framing, expected, size, true, what);
    } else {
      RawFileSource source;
      source.file = file;
      source.size = size;
      source.at = *p.appendedStart + offset;
      source.what = what;
      if (source.at > size) throw InputError(what, "DataArray offset is past the end of the file");
      if (!framing.zlib && size - source.at < expected + framing.headerWord)
        throw InputError(what, "truncated: the appended data end before the array's");
      bytes = decodeBinary(source, framing, expected, size, false, what);
    }
  } else {
    throw InputError(what, "DataArray format '" + format + "' is not ascii, binary or appended");
  }
  if (framing.bigEndian && format != "ascii") swapToHost(bytes, bytesPerValue(*type));

  RealVoxels real = toRealValues(std::span<const std::byte>(reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()),
                                 *type, {}, voxels, what);
  Volume v;
  v.dims = dims;
  v.type = real.type;
  v.bytes = std::move(real.bytes);
  v.spacing = numbersOf<3>(d.image, "Spacing", {1, 1, 1}, what);
  for (double& s : v.spacing) s = std::abs(s);
  const auto origin = numbersOf<3>(d.image, "Origin", {0, 0, 0}, what);
  const auto direction = numbersOf<9>(d.image, "Direction", {1, 0, 0, 0, 1, 0, 0, 0, 1}, what);
  // VTK's point of index (i,j,k) is Origin + Direction · ((i,j,k) − extent start) · Spacing;
  // Direction is listed row by row, so column a (index axis a) is (d[a], d[3+a], d[6+a]).
  Orientation o;
  for (int a = 0; a < 3; ++a) {
    const double length = std::hypot(direction[a], direction[3 + a], direction[6 + a]);
    if (!(length > 0)) throw InputError(what, "ImageData Direction has a zero column");
    for (int r = 0; r < 3; ++r) o.direction[3 * a + r] = direction[3 * r + a] / length;
  }
  for (int r = 0; r < 3; ++r) {
    o.origin[r] = origin[r];
    for (int a = 0; a < 3; ++a) o.origin[r] += o.direction[3 * a + r] * extent[2 * a] * v.spacing[a];
  }
  o.patient = false;
  v.orientation = o;
  return v;
}

}  // namespace lwv::kernel
