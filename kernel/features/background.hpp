// The background of a volume: the values that fill the grid's border (air around a scan, the
// empty space of a simulation). The design gallery starts it transparent; the 2-D histograms
// mark it and keep it from setting their scale.
#pragma once

#include <lwv/volume.hpp>

namespace lwv::kernel {

/// The value interval (normalized) that holds most of the grid's border voxels, when they have one.
struct BackgroundRange {
  bool found = false;
  double mode = 0;        ///< the border voxels' most common value (bin centre)
  double lo = 0, hi = 0;  ///< the narrowest interval around the mode with 90% of them
};

/// The border voxels' interval: found where 90% of them lie within a quarter of the value range.
BackgroundRange borderBackground(const lwv::VolumeView& volume);

}  // namespace lwv::kernel
