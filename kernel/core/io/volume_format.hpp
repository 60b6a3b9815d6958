// Which reader a volume path goes to: by what it is (a folder is a DICOM series), by its name's
// extension, and for files without a telling name by their first bytes (DICOM's "DICM" at 128).
#pragma once

#include <filesystem>
#include <string>

namespace lwv::kernel {

enum class VolumeFormat { Raw, Nrrd, Dicom, Nifti, MetaImage, Vti };

/// The format of `path`, which must exist. A name of a format lwv does not read (.png, .tif,
/// .vtk, .mnc, …) is refused by InputError naming `what` and the format; anything else that is
/// not recognised is read as raw (its grid from the flags or the name).
VolumeFormat detectVolumeFormat(const std::filesystem::path& path, const std::string& what);

/// The formats lwv reads, for messages: "raw, NRRD, DICOM, NIfTI, MetaImage, VTK image data (.vti)".
const char* readableFormats();

}  // namespace lwv::kernel
