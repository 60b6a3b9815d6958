// Reading volumes from files: raw (dims/type from flags or the name), .raw.gz, NRRD (.nrrd,
// detached .nhdr). Either the whole volume comes back, or an InputError naming the file and the
// reason — never a partial volume.
#pragma once

#include <array>
#include <filesystem>
#include <optional>

#include <lwv/volume.hpp>

#include "volume/volume.hpp"

namespace lwv::kernel {

struct VolumeReadOptions {
  std::optional<lwv::Dims> dims;                 ///< raw: overrides the name
  std::optional<lwv::ScalarType> type;           ///< raw: overrides the name
  std::optional<std::array<double, 3>> spacing;  ///< overrides the file's (any format)
  bool bigEndian = false;                        ///< raw: the file's byte order
  NonFinitePolicy nonFinite = NonFinitePolicy::Replace;
};

Volume readVolume(const std::filesystem::path& file, const VolumeReadOptions& options = {});

}  // namespace lwv::kernel
