#include "core/io/volume_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fstream>
#include <string_view>

#include "core/common/input_error.hpp"

namespace lwv::kernel {

namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// A DICOM Part 10 file: 128 bytes of preamble, then "DICM".
bool hasDicomMagic(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 132> head{};
  in.read(head.data(), head.size());
  return in.gcount() == static_cast<std::streamsize>(head.size()) && std::string_view(head.data() + 128, 4) == "DICM";
}

/// Names of formats people have that lwv does not read: refused by name rather than taken for
/// raw and refused for lacking a grid ("dims unknown" for a TIFF stack misleads).
constexpr std::array<std::pair<std::string_view, std::string_view>, 22> kUnsupported{{
    {".vtk", "legacy VTK"},     {".vtr", "VTK rectilinear grid"}, {".vts", "VTK structured grid"},
    {".vtu", "VTK unstructured grid"}, {".vtp", "VTK polydata"}, {".pvti", "parallel VTK image data"},
    {".tif", "TIFF"},           {".tiff", "TIFF"},                {".png", "PNG"},
    {".jpg", "JPEG"},           {".jpeg", "JPEG"},                {".bmp", "BMP"},
    {".gif", "GIF"},            {".mnc", "MINC"},                 {".mgh", "FreeSurfer MGH"},
    {".mgz", "FreeSurfer MGH"}, {".h5", "HDF5"},                  {".hdf5", "HDF5"},
    {".npy", "NumPy"},          {".zip", "zip archive"},          {".nii.bz2", "bzip2-compressed NIfTI"},
    {".lwv", "an lwv bundle (not a volume: give it to render, topology or the studio)"},
}};

/// A name that only a file would have (a folder "x.raw" is a mistake, not a DICOM series).
bool hasFileExtension(const std::string& name) {
  for (const char* e : {".raw", ".gz", ".nrrd", ".nhdr", ".nii", ".hdr", ".img", ".mha", ".mhd", ".vti", ".lwv"})
    if (endsWith(name, e)) return true;
  return false;
}

}  // namespace

const char* readableFormats() {
  return "raw, NRRD, DICOM, NIfTI, MetaImage and VTK image data (.vti)";
}

VolumeFormat detectVolumeFormat(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const std::string name = lowercase(path.filename().string());
  if (fs::is_directory(path, ec)) {
    if (hasFileExtension(name)) throw InputError(what, "not a regular file (a folder named like a volume file)");
    // bundle/assembled_bundle.hpp's manifest (named here: io sits below the bundle layer).
    if (fs::is_regular_file(path / "assembly.json", ec))
      throw InputError(what, "an assembled lwv bundle (not a volume: give it to render, topology or apply)");
    return VolumeFormat::Dicom;
  }
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return VolumeFormat::Nrrd;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz") || endsWith(name, ".hdr")) return VolumeFormat::Nifti;
  // An Analyze/NIfTI pair's image half; a lone .img is raw.
  if (endsWith(name, ".img") && fs::exists(fs::path(path).replace_extension(".hdr"), ec)) return VolumeFormat::Nifti;
  if (endsWith(name, ".mha") || endsWith(name, ".mhd")) return VolumeFormat::MetaImage;
  if (endsWith(name, ".vti")) return VolumeFormat::Vti;
  if (endsWith(name, ".dcm") || endsWith(name, ".dicom") || endsWith(name, ".ima")) return VolumeFormat::Dicom;
  for (const auto& [extension, format] : kUnsupported)
    if (endsWith(name, extension))
      throw InputError(what, "unsupported format: " + std::string(format) + " (lwv reads " + readableFormats() + ")");
  if (fs::is_regular_file(path, ec) && hasDicomMagic(path)) return VolumeFormat::Dicom;
  return VolumeFormat::Raw;
}

}  // namespace lwv::kernel
