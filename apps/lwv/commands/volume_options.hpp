// The volume flags every command that reads a volume shares (CLI.md "Volume flags").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/io/volume_reader.hpp"

namespace lwv::cli {

struct VolumeOptions {
  std::string path;
  std::vector<std::uint32_t> dims;
  std::string type;
  std::vector<double> spacing;
  bool bigEndian = false;
  std::string nonFinite = "replace";
  std::string series;               ///< DICOM: SeriesInstanceUID ("" = the largest)
  std::optional<std::uint64_t> frame;  ///< NIfTI: frame of a 4-D file

  /// Adds VOLUME (required unless `volumeRequired` is false: a command that can make its own
  /// volume) and the volume flags to a subcommand.
  void addTo(CLI::App& command, bool volumeRequired = true);
  /// Reads the volume; throws InputError.
  kernel::Volume read() const;
};

}  // namespace lwv::cli
