// Transfer functions given by points (the CLI's --tf file) and the automatic default.
//
// A spec is piecewise linear in the value normalized to [0,1] over the volume's range:
// {"points":[[v,r,g,b,a],...]}, v ascending in [0,1], colour linear RGB in [0,1], a = opacity
// per voxel of path length in [0,1]. Outside the first/last point the end values hold.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <lwv/transfer_function.hpp>
#include <lwv/volume.hpp>

namespace lwv::kernel {

struct TransferFunctionSpec {
  std::vector<std::array<float, 5>> points;  ///< v, r, g, b, a

  /// Value of the function at normalized value v.
  lwv::Rgba at(double v) const;
  /// Writes the function into every bin of one row (the value at each bin's centre).
  void fillRow(lwv::TransferFunctionTable& table, std::size_t row) const;
};

/// Parses and checks a spec; throws InputError naming `what` and the offending point.
TransferFunctionSpec parseTransferFunction(const std::string& json, const std::string& what);
TransferFunctionSpec readTransferFunction(const std::filesystem::path& file);

/// A first image that shows the data: transparent up to just above the histogram's background
/// peak, then a ramp from translucent warm tones to opaque near-white for the densest values.
TransferFunctionSpec defaultTransferFunction(const lwv::VolumeView& volume);

/// A table of `rows` branches, each filled with `spec`.
lwv::TransferFunctionTable tableFrom(const TransferFunctionSpec& spec, std::size_t rows, std::size_t bins = 256);

}  // namespace lwv::kernel
