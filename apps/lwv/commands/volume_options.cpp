#include "commands/volume_options.hpp"

#include "core/common/input_error.hpp"
#include "core/io/raw_name.hpp"

namespace lwv::cli {

void VolumeOptions::addTo(CLI::App& command, bool volumeRequired) {
  command.add_option("VOLUME", path,
                     "Volume: .raw, .raw.gz, .nrrd/.nhdr, a DICOM folder or file, .nii/.nii.gz/.hdr, .mha/.mhd, .vti")
      ->required(volumeRequired);
  command.add_option("--dims", dims, "Raw files: grid size X Y Z (else taken from the name)")->expected(3);
  command.add_option("--type", type, "Raw files: uint8|uint16|int16|float32 (else taken from the name)")
      ->check(CLI::IsMember({"uint8", "uint16", "int16", "float32"}));
  command.add_option("--spacing", spacing, "Voxel spacing SX SY SZ (overrides the file's)")->expected(3);
  command.add_flag("--big-endian", bigEndian, "Raw files: multi-byte voxels are big-endian");
  command.add_option("--nonfinite", nonFinite,
                     "NaN/Inf voxels of float data: replace (by the finite min/max) or reject")
      ->check(CLI::IsMember({"replace", "reject"}));
  command.add_option("--series", series, "DICOM: the SeriesInstanceUID to read (lwv info DIR lists them; default: the largest)");
  command.add_option("--frame", frame, "NIfTI: the frame of a 4-D file (0-based)");
}

kernel::Volume VolumeOptions::read() const {
  kernel::VolumeReadOptions o;
  if (!dims.empty()) o.dims = lwv::Dims{dims[0], dims[1], dims[2]};
  if (!type.empty()) o.type = kernel::parseScalarType(type);
  if (!spacing.empty()) o.spacing = std::array<double, 3>{spacing[0], spacing[1], spacing[2]};
  o.bigEndian = bigEndian;
  if (!series.empty()) o.series = series;
  o.frame = frame;
  o.nonFinite = nonFinite == "reject" ? kernel::NonFinitePolicy::Reject : kernel::NonFinitePolicy::Replace;
  return kernel::readVolume(path, o);
}

}  // namespace lwv::cli
