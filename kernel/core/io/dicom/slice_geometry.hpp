// How the slices of one DICOM series make a grid: sorted by their position along the slice
// normal (never by file name or instance number), spacing from PixelSpacing and the distances
// between positions. Pure geometry, without the DICOM library, so that it is tested and fuzzed
// alone. Refused with the reason: mixed orientations or sizes, gantry tilt (slices shifted in
// their own plane), missing slices, unequal spacing, two slices at one position.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <lwv/volume.hpp>

#include "core/volume/volume.hpp"

namespace lwv::kernel::dicom {

/// What one file says about where its slice lies (patient coordinates, LPS, millimetres).
struct SliceHeader {
  std::array<double, 3> position{0, 0, 0};        ///< ImagePositionPatient: centre of the first pixel
  std::array<double, 6> orientation{1, 0, 0, 0, 1, 0};  ///< ImageOrientationPatient: row, then column cosines
  std::array<double, 2> pixelSpacing{1, 1};       ///< PixelSpacing: between rows, between columns
  std::uint32_t rows = 0, columns = 0;
};

struct SeriesGeometry {
  std::vector<std::size_t> order;  ///< indices into the slices, from the lowest position along the normal
  lwv::Dims dims{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  Orientation orientation;
};

/// Relative tolerance of the slice spacing (and 0.01 mm absolute): scanners write positions to
/// a few decimals, so spacings of one series differ in their last digits.
inline constexpr double kSpacingTolerance = 0.01;

/// Arranges the slices; throws InputError naming `what` with the reason when they do not form
/// one regular grid.
SeriesGeometry arrangeSlices(std::span<const SliceHeader> slices, const std::string& what);

}  // namespace lwv::kernel::dicom
