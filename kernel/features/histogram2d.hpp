// Two-dimensional transfer-function spaces (the IS paper, §2.2): intensity against the 3-D SUSAN
// response (IS) or against the gradient magnitude (IGM), as 256 × 256 histograms of voxel counts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lwv/image.hpp>

#include "features/susan.hpp"
#include "volume/volume.hpp"

namespace lwv::kernel {

enum class FeatureSpace { IntensitySusan, IntensityGradient };

/// "is" / "igm".
const char* toString(FeatureSpace space);

/// A per-voxel second property quantized to 0..255 over [0, maxValue].
struct FeatureField {
  std::string name;     ///< "susan" or "gradient"
  double maxValue = 0;  ///< the property's value at 255, in its own units
  std::vector<std::uint8_t> values;
};

/// |∇I| by central differences (one-sided at the border) of the intensities on [0, 255], per world
/// unit (spacing), quantized over [0, the largest magnitude].
FeatureField gradientMagnitude(const Volume& volume);
FeatureField susanFeature(const SusanField& susan);

struct Histogram2D {
  FeatureSpace space = FeatureSpace::IntensitySusan;
  double yMax = 0;                    ///< the property's value at the top row
  std::vector<std::uint64_t> counts;  ///< 256 rows (property bin, 0 = none, upward) × 256 columns (intensity bin)
  std::uint64_t at(int row, int column) const { return counts[static_cast<std::size_t>(row) * 256 + static_cast<std::size_t>(column)]; }
};

/// Counts every voxel at (intensity bin, property bin); intensity over the value range.
Histogram2D histogram2d(const Volume& volume, const FeatureField& property, FeatureSpace space);

/// The histogram as a 256 × 256 grey image, log-scaled (black: empty, white: the fullest bin),
/// intensity left to right, the property bottom to top.
lwv::Image histogramImage(const Histogram2D& histogram);

}  // namespace lwv::kernel
