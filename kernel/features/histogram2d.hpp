// Two-dimensional transfer-function spaces (the IS paper, §2.2): intensity against the 3-D SUSAN
// response (IS) or against the gradient magnitude (IGM), as 256 × 256 histograms of voxel counts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <lwv/image.hpp>
#include <lwv/volume.hpp>

#include "features/susan.hpp"
#include "core/volume/volume.hpp"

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
  double xMin = 0, xMax = 0;          ///< the intensity range, in the volume's own units
  std::vector<std::uint64_t> counts;  ///< 256 rows (property bin, 0 = none, upward) × 256 columns (intensity bin)
  std::uint64_t excludedBorder = 0;   ///< voxels left out: their SUSAN mask leaves the grid
  std::uint64_t excludedBranches = 0; ///< voxels left out: outside the branches asked for
  int backgroundLo = -1, backgroundHi = -1;  ///< the background's columns [lo, hi] (-1: none found)
  std::uint64_t at(int row, int column) const { return counts[static_cast<std::size_t>(row) * 256 + static_cast<std::size_t>(column)]; }
  bool isBackground(int column) const { return backgroundLo >= 0 && column >= backgroundLo && column <= backgroundHi; }
};

/// Which voxels a histogram counts.
struct HistogramMask {
  int borderReach = 0;                          ///< leave out voxels nearer the grid's faces than this
  const std::vector<lwv::BranchId>* labels = nullptr;  ///< per voxel (with `branches`)
  std::vector<lwv::BranchId> branches;          ///< non-empty: count only voxels labelled one of these
};

/// Counts each voxel the mask keeps at (intensity bin, property bin); intensity over the value
/// range; the background's columns from the grid's border (features/background.hpp).
Histogram2D histogram2d(const Volume& volume, const FeatureField& property, FeatureSpace space, const HistogramMask& mask = {});

/// The histogram as a 256 × 256 grey image, intensity left to right, the property bottom to top:
/// log-scaled counts with the background's columns kept from setting the scale (white: the
/// fullest bin outside them; a bin of one voxel still shows), those columns tinted blue.
lwv::Image histogramImage(const Histogram2D& histogram);

/// The image with axes: ticks and numbers in the volume's units (intensity) and the property's
/// (SUSAN response, gradient magnitude), axis titles, the background's columns bracketed and named.
/// Round tick positions over [lo, hi]: steps of 1, 2 or 5 × 10^k, about five of them (the
/// plot's axes, and the studio's panel, so that both read alike).
std::vector<double> niceTicks(double lo, double hi);

lwv::Image histogramPlot(const Histogram2D& histogram, const std::string& propertyTitle);

}  // namespace lwv::kernel
