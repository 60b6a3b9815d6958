// NIfTI-1 and NIfTI-2 (.nii, .nii.gz, .hdr/.img pairs; Analyze 7.5 too) through the NIfTI C
// library (nifti2_io, which reads both versions): grid, spacing (pixdim), scl_slope/scl_inter,
// the sform (else the qform) as the patient orientation. 4-D files need --frame.
#pragma once

#include <filesystem>
#include <string>

#include "core/io/volume_reader.hpp"

namespace lwv::kernel {

/// The volume, not yet finalized (readVolume applies the spacing override and the range).
Volume readNifti(const std::filesystem::path& file, const VolumeReadOptions& options, const std::string& what);

}  // namespace lwv::kernel
