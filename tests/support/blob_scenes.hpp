// Three blobs of the same density in different places — no global 1-D transfer function tells
// them apart — as a preprocessed bundle with three branches (one per blob).
#pragma once

#include <cmath>

#include "bundle/bundle.hpp"

namespace lwv::test {

inline kernel::Bundle threeBlobs() {
  const lwv::Dims dims{48, 16, 16};
  std::vector<double> values(lwv::voxelCount(dims));
  for (std::uint32_t z = 0; z < dims[2]; ++z)
    for (std::uint32_t y = 0; y < dims[1]; ++y)
      for (std::uint32_t x = 0; x < dims[0]; ++x) {
        double f = 0;
        for (double cx : {8.0, 24.0, 40.0})
          f = std::max(f, 250.0 * std::exp(-((x - cx) * (x - cx) + (y - 7.5) * (y - 7.5) + (z - 7.5) * (z - 7.5)) / 12.0));
        values[lwv::voxelIndex(dims, x, y, z)] = f;
      }
  return kernel::makeBundle(kernel::makeVolume(dims, lwv::ScalarType::UInt8, values), "blobs",
                            {3, 0.0, kernel::topology::Measure::Persistence});
}

}  // namespace lwv::test
