// DICOM series through GDCM: a folder (searched recursively, bounded) is scanned for image
// files, which are grouped by SeriesInstanceUID; stray files that are not DICOM images (a
// DICOMDIR, a README, structured reports) are skipped and counted. A series is read slice by
// slice with GDCM's decoders (uncompressed, JPEG lossless and baseline, JPEG-LS, JPEG 2000, RLE)
// and turned into real units by each slice's RescaleSlope/Intercept.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <lwv/volume.hpp>

#include "core/io/volume_reader.hpp"
#include "core/volume/volume.hpp"

namespace lwv::kernel::dicom {

struct DicomSeries {
  std::string uid;          ///< SeriesInstanceUID
  std::string description;  ///< SeriesDescription ("" if none)
  std::string modality;     ///< CT, MR, …
  std::vector<std::filesystem::path> files;  ///< sorted along the slice normal once `problem` is empty
  lwv::Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  Orientation orientation;
  std::string problem;      ///< why it cannot be read as one volume ("" if it can)
  unsigned bitsAllocated = 16;  ///< of its first file (the reader checks every slice's)

  std::uint64_t voxels() const { return lwv::voxelCount(dims); }
};

struct DicomFolder {
  std::filesystem::path folder;
  std::vector<DicomSeries> series;   ///< largest first
  std::size_t skippedFiles = 0;      ///< files that are not DICOM images
  std::size_t malformedFiles = 0;    ///< of those, files the DICOM library failed on (counted in skippedFiles)
  std::optional<std::string> seriesOfFile;  ///< the series of the file the user named, if a file
};

/// Files a scan looks at, at most: a folder tree beyond this is refused rather than walked forever.
inline constexpr std::size_t kMaxScannedFiles = 100000;

/// Scans a folder (or the folder of one DICOM file). Throws InputError naming `what` when it
/// holds no DICOM image.
DicomFolder scanDicom(const std::filesystem::path& path, const std::string& what);

/// The series `uid` names, else the series of the file the user named, else the largest.
/// Throws InputError listing the UIDs when `uid` matches none.
const DicomSeries& chooseSeries(const DicomFolder& folder, const std::optional<std::string>& uid,
                                const std::string& what);

/// The series' voxels in real units, not yet finalized. Throws InputError naming the series (and
/// the file) with the reason.
Volume readDicomSeries(const DicomSeries& series, const std::string& what);

/// readVolume's entry: scan, choose, read.
Volume readDicom(const std::filesystem::path& path, const VolumeReadOptions& options, const std::string& what);

}  // namespace lwv::kernel::dicom
