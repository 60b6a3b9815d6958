// Reading volumes from files: raw (dims/type from flags or the name), .raw.gz, NRRD (.nrrd,
// detached .nhdr), DICOM series (a folder, or one file of the series), NIfTI-1/2, MetaImage and VTK
// image data (.vti); which one by io/volume_format.hpp. Either the whole volume comes back, in
// real units and in the file's own index order with its orientation beside it, or an InputError
// naming the file and the reason — never a partial volume.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <lwv/volume.hpp>

#include "core/volume/volume.hpp"

namespace lwv::kernel {

struct VolumeReadOptions {
  std::optional<lwv::Dims> dims;                 ///< raw: overrides the name
  std::optional<lwv::ScalarType> type;           ///< raw: overrides the name
  std::optional<std::array<double, 3>> spacing;  ///< overrides the file's (any format)
  bool bigEndian = false;                        ///< raw: the file's byte order
  std::optional<std::string> series;             ///< DICOM: the SeriesInstanceUID (else the largest)
  std::optional<std::uint64_t> frame;            ///< NIfTI: the frame of a 4-D file
  NonFinitePolicy nonFinite = NonFinitePolicy::Replace;
};

Volume readVolume(const std::filesystem::path& file, const VolumeReadOptions& options = {});

}  // namespace lwv::kernel
