// VTK XML image data (.vti): recognised by name, not read yet (issue 25, part c).
#pragma once

#include <filesystem>
#include <string>

#include "io/volume_reader.hpp"

namespace lwv::kernel {

/// Throws InputError: the format is named, not read yet.
Volume readVti(const std::filesystem::path& file, const VolumeReadOptions& options, const std::string& what);

}  // namespace lwv::kernel
