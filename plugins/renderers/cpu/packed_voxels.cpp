#include "packed_voxels.hpp"

#include <algorithm>

#include "parallel_slabs.hpp"

namespace lwv::cpu {

namespace {

std::int16_t quantize(double value, double scale, double offset) {  // round half away from zero
  const double q = std::clamp(value * scale - offset, -32768.0, 32767.0);
  return static_cast<std::int16_t>(q + (q >= 0 ? 0.5 : -0.5));
}

}  // namespace

void PackedVoxels::build(const rendering::SampledVolume& v) {
  voxels_.resize(v.values.size());
  // Slabs of slices in parallel: every voxel is written once, from reads of the scalars only.
  const std::int64_t nx = v.dims[0], ny = v.dims[1], nz = v.dims[2];
  const std::size_t row = static_cast<std::size_t>(nx), slice = row * static_cast<std::size_t>(ny);
  const float* s = v.values.data();
  const auto slab = [&](std::int64_t z0, std::int64_t z1) {
    for (std::int64_t z = z0; z < z1; ++z)
      for (std::int64_t y = 0; y < ny; ++y)
        for (std::int64_t x = 0; x < nx; ++x) {
          const std::size_t i = v.index(x, y, z);
          const bool inside = x > 0 && y > 0 && z > 0 && x + 1 < nx && y + 1 < ny && z + 1 < nz;
          // Inside, the central difference of centralDifference() without its border clamps.
          const auto difference = [&](int a, std::size_t stride) {
            return inside ? static_cast<float>(static_cast<double>(s[i + stride] - s[i - stride]) / 2.0)
                          : rendering::centralDifference(v, x, y, z, a);
          };
          voxels_[i] = {quantize(s[i], kValueScale, kValueOffset), quantize(difference(0, 1), kGradientScale, 0),
                        quantize(difference(1, row), kGradientScale, 0), quantize(difference(2, slice), kGradientScale, 0)};
        }
  };
  rendering::forEachSlab(v.dims[2], slab);
}

}  // namespace lwv::cpu
