#include "core/io/metaimage_reader.hpp"

#include <cmath>
#include <cstring>
#include <iostream>
#include <optional>
#include <sstream>

#include <metaImage.h>

#include "core/common/input_error.hpp"
#include "core/io/gzip.hpp"
#include "core/io/isolated_process.hpp"
#include "core/io/real_values.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel {

namespace {

namespace fs = std::filesystem;

/// MetaIO loops forever on some malformed headers ("NDims = -3") and reports on std::cerr: it
/// runs in a child process (io/isolated_process.hpp) that sends back what it read, and its
/// first message, which ends lwv's one line.
constexpr int kHeaderSeconds = 3;  // a real header takes milliseconds

/// MetaIO's first message, as one short clause ("" when nothing): its later lines only repeat
/// that the read failed.
std::string firstClause(std::string s) {
  const auto stop = s.find_first_of(".\n");
  if (stop != std::string::npos) s.resize(stop);
  for (char& c : s)
    if (c == '\r') c = ' ';
  return s.size() > 200 ? s.substr(0, 200) + "…" : s;
}

std::string because(const std::string& said) { return said.empty() ? "" : " (MetaIO: " + said + ")"; }

/// The header fields lwv uses, as the child sends them.
struct MetaHeader {
  bool read = false;
  std::string said;  ///< MetaIO's first message
  int nDims = 0;
  int dimSize[3] = {0, 0, 0};
  int elementType = MET_NONE;
  int channels = 1;
  bool compressed = false;
  double spacing[3] = {1, 1, 1};
  double offset[3] = {0, 0, 0};
  double matrix[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double slope = 1.0, intercept = 0.0;
  std::string dataFile;
};

template <typename T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
void take(const std::string& in, std::size_t& at, T& value) {
  if (at + sizeof value > in.size()) throw std::runtime_error("short record from MetaIO's process");
  std::memcpy(&value, in.data() + at, sizeof value);
  at += sizeof value;
}

std::string recordOf(const MetaHeader& h) {
  std::string r;
  append(r, h.read);
  append(r, h.nDims);
  append(r, h.dimSize);
  append(r, h.elementType);
  append(r, h.channels);
  append(r, h.compressed);
  append(r, h.spacing);
  append(r, h.offset);
  append(r, h.matrix);
  append(r, h.slope);
  append(r, h.intercept);
  const auto fileSize = static_cast<std::uint32_t>(std::min<std::size_t>(h.dataFile.size(), 4096));
  append(r, fileSize);
  r.append(h.dataFile, 0, fileSize);
  r.append(h.said);
  return r;
}

MetaHeader headerOf(const std::string& r) {
  MetaHeader h;
  std::size_t at = 0;
  take(r, at, h.read);
  take(r, at, h.nDims);
  take(r, at, h.dimSize);
  take(r, at, h.elementType);
  take(r, at, h.channels);
  take(r, at, h.compressed);
  take(r, at, h.spacing);
  take(r, at, h.offset);
  take(r, at, h.matrix);
  take(r, at, h.slope);
  take(r, at, h.intercept);
  std::uint32_t fileSize = 0;
  take(r, at, fileSize);
  if (at + fileSize > r.size()) throw std::runtime_error("short record from MetaIO's process");
  h.dataFile = r.substr(at, fileSize);
  h.said = r.substr(at + fileSize);
  return h;
}

/// In the child: MetaIO reads the header; its std::cerr is kept for the message.
MetaHeader readHeaderHere(const fs::path& file) {
  std::ostringstream said;
  std::cerr.rdbuf(said.rdbuf());  // the child's own stream: nothing to restore
  MetaImage image;
  MetaHeader h;
  h.read = image.Read(file.c_str(), false);
  h.said = firstClause(said.str());
  if (!h.read) return h;
  h.nDims = image.NDims();
  for (int a = 0; a < std::min(h.nDims, 3); ++a) {
    h.dimSize[a] = image.DimSize(a);
    h.spacing[a] = image.ElementSpacing(a);
    h.offset[a] = image.Offset()[a];
    for (int r = 0; r < std::min(h.nDims, 3); ++r) h.matrix[3 * a + r] = image.TransformMatrix(a, r);
  }
  h.elementType = image.ElementType();
  h.channels = image.ElementNumberOfChannels();
  h.compressed = image.CompressedData();
  h.slope = image.ElementToIntensityFunctionSlope();
  h.intercept = image.ElementToIntensityFunctionOffset();
  h.dataFile = image.ElementDataFileName() ? image.ElementDataFileName() : "";
  return h;
}

MetaHeader readHeader(const fs::path& file, const std::string& what) {
  const IsolatedRun run = runIsolated([&](RecordSink& sink) { sink.write(recordOf(readHeaderHere(file))); },
                                      std::size_t{1} << 20, kHeaderSeconds);
  if (run.records.empty())
    throw InputError(what, run.timedOut ? "not a readable MetaImage header (MetaIO did not finish reading it)"
                                        : "not a readable MetaImage header (MetaIO failed on it)");
  const MetaHeader h = headerOf(run.records.front());
  if (!h.read) throw InputError(what, "not a readable MetaImage header" + because(h.said));
  return h;
}

std::optional<StoredType> storedTypeOf(int type) {
  switch (type) {
    case MET_CHAR: return StoredType::Int8;
    case MET_UCHAR: return StoredType::UInt8;
    case MET_SHORT: return StoredType::Int16;
    case MET_USHORT: return StoredType::UInt16;
    case MET_INT: case MET_LONG: return StoredType::Int32;
    case MET_UINT: case MET_ULONG: return StoredType::UInt32;
    case MET_LONG_LONG: return StoredType::Int64;
    case MET_ULONG_LONG: return StoredType::UInt64;
    case MET_FLOAT: return StoredType::Float32;
    case MET_DOUBLE: return StoredType::Float64;
    default: return std::nullopt;
  }
}

lwv::Dims gridOf(const MetaHeader& h, const std::string& what) {
  if (h.nDims < 2 || h.nDims > 3)
    throw InputError(what, "NDims = " + std::to_string(h.nDims) + ": lwv reads 2-D and 3-D images");
  lwv::Dims dims{1, 1, 1};
  for (int axis = 0; axis < h.nDims; ++axis) {
    if (h.dimSize[axis] < 1) throw InputError(what, "DimSize " + std::to_string(axis) + " is " + std::to_string(h.dimSize[axis]));
    dims[axis] = static_cast<std::uint32_t>(h.dimSize[axis]);
  }
  checkedVoxelCount(dims, what);
  return dims;
}

/// The data file named by ElementDataFile (LOCAL: the header's own file).
fs::path dataFileOf(const MetaHeader& h, const fs::path& header, const std::string& what) {
  const std::string& name = h.dataFile;
  if (name.empty()) throw InputError(what, "no ElementDataFile");
  if (name == "LOCAL" || name == "Local" || name == "local") return header;
  if (name.rfind("LIST", 0) == 0 || name.find('%') != std::string::npos)
    throw InputError(what, "ElementDataFile '" + name + "': data split over several files is not supported");
  const fs::path data(name);
  return data.is_absolute() ? data : header.parent_path() / data;
}

/// The data must be in the file before anything of the promised size is allocated.
void checkDataSize(const MetaHeader& h, const fs::path& data, std::uint64_t expected, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(data, ec)) throw InputError(what, "its data file " + data.string() + " is missing");
  const std::uint64_t size = fs::file_size(data, ec);
  if (ec) throw InputError(what, "its data file " + data.string() + " cannot be read");
  if (h.compressed) {
    checkInflatable(size, expected, what);
  } else if (size < expected) {
    throw InputError(what, "truncated: " + std::to_string(size) + " bytes of data, the header promises " +
                               std::to_string(expected));
  }
}

Orientation orientationOf(const MetaHeader& h) {
  Orientation o;
  const int n = h.nDims;
  for (int a = 0; a < n; ++a) {
    o.origin[a] = h.offset[a];
    double length = 0;
    for (int r = 0; r < n; ++r) length += h.matrix[3 * a + r] * h.matrix[3 * a + r];
    length = std::sqrt(length);
    if (!(length > 0.0) || !std::isfinite(length)) return Orientation{};
    for (int r = 0; r < 3; ++r) o.direction[3 * a + r] = r < n ? h.matrix[3 * a + r] / length : 0.0;
  }
  for (double x : o.origin)
    if (!std::isfinite(x)) return Orientation{};
  // A header without TransformMatrix reads as the identity: no orientation was given then.
  o.patient = o.direction != Orientation{}.direction || o.origin != Orientation{}.origin;
  return o;
}

/// Reads the voxels into `out` (the promised size, shared with the child that reads them).
void readVoxels(const fs::path& file, SharedBuffer& out, const std::string& what) {
  const IsolatedRun run = runIsolated(
      [&](RecordSink& sink) {
        std::ostringstream said;
        std::cerr.rdbuf(said.rdbuf());
        MetaImage reader;
        const bool ok = reader.Read(file.c_str(), true, out.data());
        std::string record(1, ok ? 'k' : 'e');
        record += firstClause(said.str());
        sink.write(record);
      },
      std::size_t{1} << 20);
  if (run.records.empty()) throw InputError(what, "its data could not be read (MetaIO failed on them)");
  const std::string& r = run.records.front();
  if (r[0] != 'k') throw InputError(what, "its data could not be read" + because(r.substr(1)));
}

}  // namespace

Volume readMetaImage(const fs::path& file, const VolumeReadOptions&, const std::string& what) {
  const MetaHeader h = readHeader(file, what);
  const auto stored = storedTypeOf(h.elementType);
  if (!stored) throw InputError(what, "unsupported ElementType (lwv reads scalar integers and floats)");
  if (h.channels != 1)
    throw InputError(what, std::to_string(h.channels) + " channels per voxel: lwv reads scalar volumes");
  const lwv::Dims dims = gridOf(h, what);
  const std::uint64_t voxels = lwv::voxelCount(dims);
  const std::uint64_t expected = voxels * bytesPerValue(*stored);
  checkDataSize(h, dataFileOf(h, file, what), expected, what);

  memory::ensureFits(what, "reading the voxels", expected);
  SharedBuffer bytes(expected);
  readVoxels(file, bytes, what);
  const LinearMap scaling{h.slope == 0.0 ? 1.0 : h.slope, h.intercept};
  RealVoxels real = toRealValues(std::span<const std::byte>(bytes.data(), expected), *stored,
                                 std::span<const LinearMap>(&scaling, 1), voxels, what);
  Volume v;
  v.dims = dims;
  v.type = real.type;
  v.bytes = std::move(real.bytes);
  v.spacing = {h.spacing[0], h.spacing[1], h.nDims > 2 ? h.spacing[2] : 1.0};
  v.orientation = orientationOf(h);
  return v;
}

}  // namespace lwv::kernel
