// MetaImage (.mha with the data inside, .mhd with a data file beside it; raw or zlib-compressed)
// through MetaIO, the reference reader that ITK and VTK ship (here ITK's libITKMetaIO). Offset
// and TransformMatrix are the orientation (ITK's convention: LPS, row a of the matrix is the
// direction of index axis a).
#pragma once

#include <filesystem>
#include <string>

#include "core/io/volume_reader.hpp"

namespace lwv::kernel {

/// The volume, not yet finalized (readVolume applies the spacing override and the range).
Volume readMetaImage(const std::filesystem::path& file, const VolumeReadOptions& options, const std::string& what);

}  // namespace lwv::kernel
