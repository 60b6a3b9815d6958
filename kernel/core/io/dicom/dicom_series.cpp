#include "core/io/dicom/dicom_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>

#include <gdcmImageHelper.h>
#include <gdcmImageReader.h>
#include <gdcmScanner.h>
#include <gdcmTrace.h>

#include "core/common/input_error.hpp"
#include "core/io/isolated_process.hpp"
#include "core/io/dicom/slice_geometry.hpp"
#include "core/io/real_values.hpp"
#include "core/memory/memory_guard.hpp"

namespace lwv::kernel::dicom {

namespace {

namespace fs = std::filesystem;

const gdcm::Tag kSeriesUid(0x0020, 0x000e), kSeriesDescription(0x0008, 0x103e), kModality(0x0008, 0x0060),
    kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kPixelSpacing(0x0028, 0x0030), kRows(0x0028, 0x0010),
    kColumns(0x0028, 0x0011), kFrames(0x0028, 0x0008), kSamplesPerPixel(0x0028, 0x0002),
    kBitsAllocated(0x0028, 0x0100);

/// The tags a scan reads of every file, in the order of ScannedFile::values.
const std::array<gdcm::Tag, 11> kScannedTags{kSeriesUid,   kSeriesDescription, kModality,        kPosition,
                                             kOrientation, kPixelSpacing,      kRows,            kColumns,
                                             kFrames,      kSamplesPerPixel,   kBitsAllocated};

enum TagIndex : std::size_t {
  SeriesUid, SeriesDescription, Modality, Position, Orientation_, PixelSpacing, Rows, Columns, Frames,
  SamplesPerPixel, BitsAllocated
};

/// What the scan found in one file (values as GDCM's string filter gives them).
struct ScannedFile {
  bool dicom = false;
  bool malformed = false;  ///< the library failed on it (it aborted the scanning child)
  std::array<std::optional<std::string>, kScannedTags.size()> values;
  const char* value(TagIndex t) const { return values[t] ? values[t]->c_str() : nullptr; }
};

/// Records exchanged with the child process: fixed-size fields appended and read back in order.
template <typename T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

template <typename T>
T take(const std::string& in, std::size_t& at) {
  T value{};
  if (at + sizeof value > in.size()) throw std::runtime_error("short record from the DICOM scan");
  std::memcpy(&value, in.data() + at, sizeof value);
  at += sizeof value;
  return value;
}

/// GDCM's own messages go to std::cerr; lwv reports one line itself. Its rescale is applied to
/// every modality (by default GDCM drops it where the IOD has none, as for MR), as ITK does.
void configureGdcm() {
  static const bool configured = [] {
    gdcm::Trace::SetDebug(false);
    gdcm::Trace::SetWarning(false);
    gdcm::Trace::SetError(false);
    gdcm::ImageHelper::SetForceRescaleInterceptSlope(true);
    return true;
  }();
  (void)configured;
}

std::string trimmed(const char* value) {
  std::string s = value ? value : "";
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && s[start] == ' ') ++start;
  return s.substr(start);
}

/// A DICOM multi-valued number ("0.5\0.5"); nullopt unless it has exactly N finite values.
template <std::size_t N>
std::optional<std::array<double, N>> numbers(const char* value) {
  if (!value) return std::nullopt;
  std::array<double, N> out{};
  const std::string s = trimmed(value);
  std::size_t start = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t end = std::min(s.find('\\', start), s.size());
    const std::string part = s.substr(start, end - start);
    char* stop = nullptr;
    out[i] = std::strtod(part.c_str(), &stop);
    if (part.empty() || stop == part.c_str() || !std::isfinite(out[i])) return std::nullopt;
    if (i + 1 < N && end == s.size()) return std::nullopt;
    start = end + 1;
  }
  return out;
}

std::uint32_t count(const char* value) {
  const auto n = numbers<1>(value);
  return n && (*n)[0] >= 0 && (*n)[0] < 1e9 ? static_cast<std::uint32_t>((*n)[0]) : 0;
}

std::vector<std::string> filesUnder(const fs::path& folder, const std::string& what) {
  std::vector<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw InputError(what, "cannot list the folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(what, "cannot list the folder: " + ec.message());
    std::error_code typeError;
    if (!it->is_regular_file(typeError)) continue;
    if (files.size() == kMaxScannedFiles)
      throw InputError(what, "more than " + std::to_string(kMaxScannedFiles) +
                                 " files under the folder: give the folder of one series");
    files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string seriesLabel(const DicomSeries& s) {
  return "series " + s.uid + (s.description.empty() ? "" : " (" + s.description + ")");
}

std::string scanRecord(const gdcm::Scanner& scanner, const std::string& file) {
  std::string record;
  const bool dicom = scanner.IsKey(file.c_str());
  append(record, static_cast<std::uint8_t>(dicom));
  for (const gdcm::Tag& t : kScannedTags) {
    const char* value = dicom ? scanner.GetValue(file.c_str(), t) : nullptr;
    append(record, static_cast<std::uint32_t>(value ? std::min<std::size_t>(std::strlen(value), 1u << 16) : 0xffffffffu));
    if (value) record.append(value, std::min<std::size_t>(std::strlen(value), 1u << 16));
  }
  return record;
}

ScannedFile scannedOf(const std::string& record) {
  ScannedFile f;
  std::size_t at = 0;
  f.dicom = take<std::uint8_t>(record, at) != 0;
  for (auto& value : f.values) {
    const auto size = take<std::uint32_t>(record, at);
    if (size == 0xffffffffu) continue;
    if (at + size > record.size()) throw std::runtime_error("short record from the DICOM scan");
    value = record.substr(at, size);
    at += size;
  }
  return f;
}

/// Each file's tags, read by GDCM in a child process (io/isolated_process.hpp). A file that
/// kills the child is counted as malformed and skipped; the scan goes on in a new child from the
/// file after it.
std::vector<ScannedFile> scanFiles(const std::vector<std::string>& files, std::size_t& malformed) {
  std::vector<ScannedFile> scanned(files.size());
  std::size_t next = 0;
  while (next < files.size()) {
    const std::size_t start = next;
    const IsolatedRun run = runIsolated(
        [&](RecordSink& sink) {
          configureGdcm();
          for (std::size_t i = start; i < files.size(); ++i) {
            gdcm::Scanner scanner;
            for (const gdcm::Tag& t : kScannedTags) scanner.AddTag(t);
            scanner.Scan({files[i]});
            if (!sink.write(scanRecord(scanner, files[i]))) return;
          }
        },
        std::size_t{1} << 30, 30);
    for (const std::string& record : run.records) scanned[next++] = scannedOf(record);
    if (run.crashed && next < files.size()) {
      ++malformed;  // the file the child was reading when it died
      scanned[next++].malformed = true;
    }
  }
  return scanned;
}

/// Groups the scanned image files by series and arranges each one's slices.
std::vector<DicomSeries> groupSeries(const std::vector<ScannedFile>& scanned, const std::vector<std::string>& files,
                                     std::size_t& skipped) {
  std::map<std::string, DicomSeries> byUid;
  std::map<std::string, std::vector<SliceHeader>> slicesByUid;
  std::map<std::string, std::string> problems;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const std::string& file = files[f];
    const ScannedFile& tags = scanned[f];
    const char* uid = tags.dicom ? tags.value(SeriesUid) : nullptr;
    const std::uint32_t rows = count(tags.value(Rows));
    const std::uint32_t columns = count(tags.value(Columns));
    if (!uid || trimmed(uid).empty() || rows == 0 || columns == 0) {
      ++skipped;  // not DICOM, or DICOM without an image (DICOMDIR, a report)
      continue;
    }
    DicomSeries& series = byUid[trimmed(uid)];
    if (series.files.empty()) {
      series.uid = trimmed(uid);
      series.description = trimmed(tags.value(SeriesDescription));
      series.modality = trimmed(tags.value(Modality));
      series.bitsAllocated = count(tags.value(BitsAllocated));
    }
    series.files.emplace_back(file);
    SliceHeader slice;
    slice.rows = rows;
    slice.columns = columns;
    const auto position = numbers<3>(tags.value(Position));
    const auto orientation = numbers<6>(tags.value(Orientation_));
    const auto spacing = numbers<2>(tags.value(PixelSpacing));
    if (position) slice.position = *position;
    if (orientation) slice.orientation = *orientation;
    if (spacing) slice.pixelSpacing = *spacing;
    std::string& problem = problems[series.uid];
    if (problem.empty() && count(tags.value(Frames)) > 1)
      problem = "multi-frame files are not supported yet (" + fs::path(file).filename().string() + ")";
    if (problem.empty() && count(tags.value(SamplesPerPixel)) > 1)
      problem = "colour images (SamplesPerPixel > 1): lwv reads scalar volumes";
    const unsigned bits = count(tags.value(BitsAllocated));
    if (problem.empty() && bits != 8 && bits != 16 && bits != 32)
      problem = "BitsAllocated " + std::to_string(bits) + " (lwv reads 8, 16 and 32)";
    if (problem.empty() && bits != series.bitsAllocated) problem = "slices of different BitsAllocated";
    if (problem.empty() && (!position || !orientation))
      problem = "no ImagePositionPatient/ImageOrientationPatient in " + fs::path(file).filename().string();
    slicesByUid[series.uid].push_back(slice);
  }
  std::vector<DicomSeries> out;
  for (auto& [uid, series] : byUid) {
    const std::vector<SliceHeader>& slices = slicesByUid[uid];
    series.dims = {slices.front().columns, slices.front().rows, static_cast<std::uint32_t>(slices.size())};
    series.problem = problems[uid];
    // One slice without a position (a secondary capture) is still a volume of one slice.
    if (series.problem.rfind("no ImagePosition", 0) == 0 && slices.size() == 1) series.problem.clear();
    if (series.problem.empty()) {
      try {
        const SeriesGeometry g = arrangeSlices(slices, seriesLabel(series));
        std::vector<fs::path> sorted;
        for (std::size_t i : g.order) sorted.push_back(series.files[i]);
        series.files = std::move(sorted);
        series.dims = g.dims;
        series.spacing = g.spacing;
        series.orientation = g.orientation;
      } catch (const InputError& e) {
        series.problem = e.reason();
      }
    }
    out.push_back(std::move(series));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const DicomSeries& a, const DicomSeries& b) { return a.voxels() > b.voxels(); });
  return out;
}

std::optional<StoredType> storedTypeOf(const gdcm::PixelFormat& format) {
  switch (format.GetScalarType()) {
    case gdcm::PixelFormat::UINT8: return StoredType::UInt8;
    case gdcm::PixelFormat::INT8: return StoredType::Int8;
    case gdcm::PixelFormat::UINT12: case gdcm::PixelFormat::UINT16: return StoredType::UInt16;
    case gdcm::PixelFormat::INT12: case gdcm::PixelFormat::INT16: return StoredType::Int16;
    case gdcm::PixelFormat::UINT32: return StoredType::UInt32;
    case gdcm::PixelFormat::INT32: return StoredType::Int32;
    default: return std::nullopt;
  }
}

/// 12-bit (any BitsStored < 16) values in 16-bit words: the bits above HighBit may hold overlays,
/// and signed values need their sign bit extended.
void keepStoredBits(std::byte* slice, std::size_t values, const gdcm::PixelFormat& format) {
  const unsigned stored = format.GetBitsStored(), high = format.GetHighBit();
  if (format.GetBitsAllocated() != 16 || stored >= 16 || stored == 0 || high + 1 < stored) return;
  const unsigned shift = high + 1 - stored;
  const std::uint32_t mask = (1u << stored) - 1u;
  const bool isSigned = format.GetPixelRepresentation() == 1;
  auto* words = reinterpret_cast<std::uint16_t*>(slice);
  for (std::size_t i = 0; i < values; ++i) {
    std::uint32_t v = (static_cast<std::uint32_t>(words[i]) >> shift) & mask;
    if (isSigned && (v & (1u << (stored - 1)))) v |= ~mask;  // two's complement in 16 bits
    words[i] = static_cast<std::uint16_t>(v);
  }
}

/// What one decoded slice was: its stored type and its rescale.
struct DecodedSlice {
  StoredType type = StoredType::UInt8;
  LinearMap rescale;
};

/// Decodes the slices of a series (in the child process: GDCM may abort on a malformed file).
struct SliceDecoder {
  const DicomSeries& series;
  std::size_t sliceVoxels = 0;
  std::size_t sliceBytes = 0;  ///< from the scanned BitsAllocated
  std::optional<StoredType> type;

  /// Decodes the slice in `file` into `out` (sliceBytes); throws InputError with the reason.
  DecodedSlice decode(const fs::path& file, std::byte* out) {
    gdcm::ImageReader reader;
    reader.SetFileName(file.c_str());
    if (!reader.Read()) throw InputError(file.filename().string(), "not a readable DICOM image");
    const gdcm::Image& image = reader.GetImage();
    auto refuse = [&](const std::string& reason) { throw InputError(file.filename().string(), reason); };
    if (image.GetNumberOfDimensions() > 2 && image.GetDimension(2) > 1) refuse("multi-frame file");
    if (image.GetDimension(0) != series.dims[0] || image.GetDimension(1) != series.dims[1])
      refuse("its size differs from the series'");
    const gdcm::PixelFormat& format = image.GetPixelFormat();
    const auto pi = image.GetPhotometricInterpretation();
    if (format.GetSamplesPerPixel() != 1 ||
        (pi != gdcm::PhotometricInterpretation::MONOCHROME1 && pi != gdcm::PhotometricInterpretation::MONOCHROME2))
      refuse(std::string("photometric interpretation ") + gdcm::PhotometricInterpretation::GetPIString(pi) +
             ": lwv reads greyscale (MONOCHROME) images");
    const auto sliceType = storedTypeOf(format);
    if (!sliceType) refuse(std::string("unsupported pixel type ") + format.GetScalarTypeAsString());
    if (type && *type != *sliceType) refuse("its pixel type differs from the other slices'");
    type = sliceType;
    if (sliceVoxels * bytesPerValue(*type) != sliceBytes || image.GetBufferLength() != sliceBytes)
      refuse("pixel data of unexpected length");
    if (!image.GetBuffer(reinterpret_cast<char*>(out)))
      refuse(std::string("pixel data could not be decoded (transfer syntax ") + image.GetTransferSyntax().GetString() +
             ")");
    keepStoredBits(out, sliceVoxels, format);
    return {*type, {image.GetSlope(), image.GetIntercept()}};
  }
};

std::string sliceRecord(const DecodedSlice& slice) {
  std::string r = "k";
  append(r, static_cast<std::uint8_t>(slice.type));
  append(r, slice.rescale.slope);
  append(r, slice.rescale.intercept);
  return r;
}

DecodedSlice sliceOf(const std::string& record) {
  std::size_t at = 1;
  DecodedSlice s;
  s.type = static_cast<StoredType>(std::min<std::uint8_t>(take<std::uint8_t>(record, at), 9));
  s.rescale.slope = take<double>(record, at);
  s.rescale.intercept = take<double>(record, at);
  return s;
}

}  // namespace

DicomFolder scanDicom(const fs::path& path, const std::string& what) {
  DicomFolder folder;
  std::error_code ec;
  const bool isFolder = fs::is_directory(path, ec);
  folder.folder = isFolder ? path : path.parent_path();
  if (folder.folder.empty()) folder.folder = ".";
  const std::vector<std::string> files = filesUnder(folder.folder, what);
  const std::vector<ScannedFile> scanned = scanFiles(files, folder.malformedFiles);
  folder.series = groupSeries(scanned, files, folder.skippedFiles);
  if (!isFolder) {
    const auto self = std::find(files.begin(), files.end(), path.string());
    const ScannedFile* tags = self == files.end() ? nullptr : &scanned[static_cast<std::size_t>(self - files.begin())];
    if (tags && tags->malformed)
      throw InputError(what, "the DICOM library failed on this file (malformed or truncated DICOM)");
    if (!tags || !tags->dicom || !tags->value(SeriesUid) || trimmed(tags->value(SeriesUid)).empty())
      throw InputError(what, "not a DICOM image file");
    folder.seriesOfFile = trimmed(tags->value(SeriesUid));
  }
  if (folder.series.empty())
    throw InputError(what, "no DICOM images in the folder (" + std::to_string(folder.skippedFiles) +
                               " other files skipped)");
  return folder;
}

const DicomSeries& chooseSeries(const DicomFolder& folder, const std::optional<std::string>& uid,
                                const std::string& what) {
  const std::optional<std::string>& wanted = uid ? uid : folder.seriesOfFile;
  if (!wanted) return folder.series.front();
  for (const DicomSeries& s : folder.series)
    if (s.uid == *wanted) return s;
  std::string known;
  for (const DicomSeries& s : folder.series) known += (known.empty() ? "" : ", ") + s.uid;
  throw InputError(what, "no series " + *wanted + " here (series: " + known + ")");
}

Volume readDicomSeries(const DicomSeries& series, const std::string& what) {
  if (!series.problem.empty()) throw InputError(what, seriesLabel(series) + ": " + series.problem);
  const std::uint64_t voxels = checkedVoxelCount(series.dims, what);
  SliceDecoder decoder{series, std::size_t{series.dims[0]} * series.dims[1],
                       std::size_t{series.dims[0]} * series.dims[1] * (series.bitsAllocated / 8), std::nullopt};
  memory::ensureFits(what, "reading the voxels", decoder.sliceBytes * series.files.size());
  SharedBuffer stored(decoder.sliceBytes * series.files.size());
  // The child decodes slice after slice into the shared buffer and reports each one (or why it
  // could not); the parent learns from the records which file a crash happened in.
  const IsolatedRun run = runIsolated(
      [&](RecordSink& sink) {
        configureGdcm();
        for (std::size_t k = 0; k < series.files.size(); ++k) {
          try {
            const DecodedSlice slice = decoder.decode(series.files[k], stored.data() + k * decoder.sliceBytes);
            if (!sink.write(sliceRecord(slice))) return;
          } catch (const InputError& e) {
            sink.write(std::string("e") + e.what());
            return;
          }
        }
      },
      std::size_t{64} << 20, 120);
  std::vector<LinearMap> rescale;
  std::optional<StoredType> type;
  for (const std::string& record : run.records) {
    if (!record.empty() && record[0] == 'e') throw InputError(what, seriesLabel(series) + ", " + record.substr(1));
    const DecodedSlice slice = sliceOf(record);
    type = slice.type;
    rescale.push_back(slice.rescale);
  }
  if (rescale.size() < series.files.size() || !type)
    throw InputError(what, seriesLabel(series) + ", " +
                               series.files[std::min(rescale.size(), series.files.size() - 1)].filename().string() +
                               ": the DICOM library failed on this file (malformed or truncated)");
  const std::span<const std::byte> bytes(stored.data(), voxels * bytesPerValue(*type));
  RealVoxels real = toRealValues(bytes, *type, rescale, decoder.sliceVoxels, what);
  Volume v;
  v.dims = series.dims;
  v.spacing = series.spacing;
  v.type = real.type;
  v.bytes = std::move(real.bytes);
  v.orientation = series.orientation;
  return v;
}

Volume readDicom(const fs::path& path, const VolumeReadOptions& options, const std::string& what) {
  const DicomFolder folder = scanDicom(path, what);
  const DicomSeries& chosen = chooseSeries(folder, options.series, what);
  if (!chosen.problem.empty() && folder.series.size() > 1) {
    // Name the others, so that the user can pick one that reads.
    std::string others;
    for (const DicomSeries& s : folder.series)
      if (&s != &chosen)
        others += (others.empty() ? "" : ", ") + s.uid + " (" + std::to_string(s.dims[0]) + "x" +
                  std::to_string(s.dims[1]) + "x" + std::to_string(s.dims[2]) + ")";
    throw InputError(what, seriesLabel(chosen) + ": " + chosen.problem + "; the folder's other series: " + others +
                               " (choose one with --series UID)");
  }
  return readDicomSeries(chosen, what);
}

}  // namespace lwv::kernel::dicom
