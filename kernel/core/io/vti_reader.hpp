// VTK XML image data (.vti, ParaView's and VTK's own): the XML through expat; the point data's
// scalar array inline (ascii or base64) or appended (raw or base64), uncompressed or compressed by
// vtkZLibDataCompressor, with 32- or 64-bit block headers, either byte order. One piece whose
// extent is the whole extent; Origin, Spacing and Direction as the orientation (VTK's world has no
// patient axes, so `patient` stays false).
#pragma once

#include <filesystem>
#include <string>

#include "core/io/volume_reader.hpp"

namespace lwv::kernel {

/// The volume, not yet finalized (readVolume applies the spacing override and the range).
Volume readVti(const std::filesystem::path& file, const VolumeReadOptions& options, const std::string& what);

}  // namespace lwv::kernel
