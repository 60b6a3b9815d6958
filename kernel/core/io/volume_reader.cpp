#include "core/io/volume_reader.hpp"

#include <fstream>
#include <limits>
#include <string>

#include "core/common/input_error.hpp"
#include "core/memory/memory_guard.hpp"
#include "core/io/byte_order.hpp"
#include "core/io/dicom/dicom_series.hpp"
#include "core/io/gzip.hpp"
#include "core/io/metaimage_reader.hpp"
#include "core/io/nifti_reader.hpp"
#include "core/io/nrrd_header.hpp"
#include "core/io/raw_name.hpp"
#include "core/io/volume_format.hpp"
#include "core/io/vti_reader.hpp"

namespace lwv::kernel {

namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::uint64_t fileSize(const fs::path& file, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(what, "no such file");
  if (!fs::is_regular_file(file, ec)) throw InputError(what, "not a regular file");
  const auto size = fs::file_size(file, ec);
  if (ec) throw InputError(what, "cannot read: " + ec.message());
  return size;
}

std::vector<std::byte> readBytes(const fs::path& file, std::uint64_t offset, std::uint64_t count,
                                 const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(what, "cannot open for reading");
  in.seekg(static_cast<std::streamoff>(offset));
  memory::ensureFits(what, "reading the voxels", count);
  std::vector<std::byte> bytes(count);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count)
    throw InputError(what, "truncated: read " + std::to_string(in.gcount()) + " of " + std::to_string(count) +
                               " bytes");
  return bytes;
}

Volume assemble(lwv::Dims dims, lwv::ScalarType type, std::array<double, 3> spacing, std::vector<std::byte> bytes,
                bool bigEndian, const VolumeReadOptions& options, const std::string& what) {
  Volume v;
  v.dims = dims;
  v.type = type;
  v.spacing = options.spacing.value_or(spacing);
  checkSpacing(v.spacing, what);
  toHostOrder(bytes, type, bigEndian);
  v.bytes = std::move(bytes);
  finalizeVolume(v, options.nonFinite, what);
  return v;
}

Volume readRaw(const fs::path& file, const VolumeReadOptions& options, const std::string& what, bool gz) {
  const RawNameInfo fromName = parseRawName(file.filename().string());
  const auto dims = options.dims ? options.dims : fromName.dims;
  const auto type = options.type ? options.type : fromName.type;
  if (!dims)
    throw InputError(what, std::string("dims unknown: not a format read from its header (") + readableFormats() +
                               "); as raw, give --dims X Y Z or name the file like vol_64x64x64_uint8.raw");
  if (!type) throw InputError(what, "type unknown: give --type uint8|uint16|int16|float32 or put it in the name");
  const std::uint64_t expected = checkedVoxelCount(*dims, what) * lwv::bytesPerVoxel(*type);
  const std::uint64_t size = fileSize(file, what);
  std::vector<std::byte> bytes;
  if (gz) {
    bytes = inflateFile(file, 0, expected, what);
  } else {
    if (size != expected)
      throw InputError(what, "size " + std::to_string(size) + " bytes does not match " + std::to_string((*dims)[0]) +
                                 "x" + std::to_string((*dims)[1]) + "x" + std::to_string((*dims)[2]) + " " +
                                 lwv::toString(*type) + " (" + std::to_string(expected) + " bytes)");
    bytes = readBytes(file, 0, expected, what);
  }
  return assemble(*dims, *type, {1.0, 1.0, 1.0}, std::move(bytes), options.bigEndian, options, what);
}

std::string readHeaderText(const fs::path& file, const std::string& what) {
  constexpr std::size_t kMaxHeader = 1 << 20;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(what, "cannot open for reading");
  std::string text(kMaxHeader, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  // A header cut at the limit would be parsed as if it ended there (and reported as lacking a
  // field it has further on): say what is wrong instead.
  if (text.size() == kMaxHeader && text.find("\n\n") == std::string::npos && text.find("\n\r\n") == std::string::npos)
    throw InputError(what, "NRRD header is longer than 1 MiB (no blank line ends it within the first 1 MiB)");
  return text;
}

// Offset of the data after `lineSkip` lines of a file starting at `start`.
std::uint64_t skipLines(const fs::path& file, std::uint64_t start, std::int64_t lines, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(start));
  for (std::int64_t i = 0; i < lines; ++i) {
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    if (!in) throw InputError(what, "truncated: fewer lines than 'line skip'");
  }
  return static_cast<std::uint64_t>(in.tellg());
}

Volume readNrrd(const fs::path& file, const VolumeReadOptions& options, const std::string& what) {
  fileSize(file, what);
  const NrrdHeader h = parseNrrdHeader(readHeaderText(file, what), what);
  fs::path dataFile = file;
  std::uint64_t offset = h.headerBytes;
  if (!h.dataFile.empty()) {
    dataFile = fs::path(h.dataFile).is_absolute() ? fs::path(h.dataFile) : file.parent_path() / h.dataFile;
    offset = 0;
  } else if (!h.terminated) {
    throw InputError(what, "NRRD header has no blank line before the data");
  }
  const std::string dataWhat = dataFile == file ? what : what + " (data file " + dataFile.string() + ")";
  const std::uint64_t size = fileSize(dataFile, dataWhat);
  const std::uint64_t expected = checkedVoxelCount(h.dims, what) * lwv::bytesPerVoxel(h.type);
  offset = skipLines(dataFile, offset, h.lineSkip, dataWhat);
  std::vector<std::byte> bytes;
  if (h.encoding == NrrdEncoding::Gzip) {
    if (h.byteSkip > 0) throw InputError(what, "NRRD 'byte skip' with gzip encoding is not supported");
    bytes = inflateFile(dataFile, offset, expected, dataWhat);
  } else {
    if (h.byteSkip == -1) {
      if (size < expected) throw InputError(dataWhat, "truncated: file smaller than the volume");
      offset = size - expected;
    } else {
      offset += static_cast<std::uint64_t>(h.byteSkip);
    }
    if (offset > size || size - offset < expected)
      throw InputError(dataWhat, "truncated: " + std::to_string(offset > size ? 0 : size - offset) +
                                     " data bytes, expected " + std::to_string(expected));
    if (size - offset > expected)
      throw InputError(dataWhat, "has " + std::to_string(size - offset - expected) + " bytes after the volume's data");
    bytes = readBytes(dataFile, offset, expected, dataWhat);
  }
  Volume v = assemble(h.dims, h.type, h.spacing, std::move(bytes), h.bigEndian, options, what);
  v.orientation = h.orientation;
  return v;
}

/// The formats read by a library, whose readers hand back the voxels, spacing and orientation:
/// the spacing override and the range are applied here, once for all.
Volume finalized(Volume v, const VolumeReadOptions& options, const std::string& what) {
  if (options.spacing) v.spacing = *options.spacing;
  checkSpacing(v.spacing, what);
  finalizeVolume(v, options.nonFinite, what);
  return v;
}

/// Flags that only one format reads, refused for the others rather than ignored.
void checkFlagsFit(VolumeFormat format, const VolumeReadOptions& options, const std::string& what) {
  if (options.series && format != VolumeFormat::Dicom) throw InputError(what, "--series is for DICOM folders");
  if (options.frame && format != VolumeFormat::Nifti) throw InputError(what, "--frame is for 4-D NIfTI files");
}

}  // namespace

Volume readVolume(const fs::path& file, const VolumeReadOptions& options) {
  const std::string what = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError(what, "no such file");
  // A missing file is reported as such, before anything about its format.
  const VolumeFormat format = detectVolumeFormat(file, what);
  checkFlagsFit(format, options, what);
  if (format != VolumeFormat::Dicom) fileSize(file, what);
  switch (format) {
    case VolumeFormat::Nrrd: return readNrrd(file, options, what);
    case VolumeFormat::Dicom: return finalized(dicom::readDicom(file, options, what), options, what);
    case VolumeFormat::Nifti: return finalized(readNifti(file, options, what), options, what);
    case VolumeFormat::MetaImage: return finalized(readMetaImage(file, options, what), options, what);
    case VolumeFormat::Vti: return finalized(readVti(file, options, what), options, what);
    case VolumeFormat::Raw: break;
  }
  return readRaw(file, options, what, endsWith(file.filename().string(), ".gz"));
}

}  // namespace lwv::kernel
