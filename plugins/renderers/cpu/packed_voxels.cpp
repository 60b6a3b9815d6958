#include "packed_voxels.hpp"

#include <algorithm>

namespace lwv::cpu {

void PackedVoxels::build(const rendering::SampledVolume& v) {
  voxels_.resize(v.values.size());
  for (std::int64_t z = 0; z < v.dims[2]; ++z)
    for (std::int64_t y = 0; y < v.dims[1]; ++y)
      for (std::int64_t x = 0; x < v.dims[0]; ++x) {
        const std::size_t i = v.index(x, y, z);
        const auto quantize = [](double value, double scale, double offset) {  // round half away from zero
          const double q = std::clamp(value * scale - offset, -32768.0, 32767.0);
          return static_cast<std::int16_t>(q + (q >= 0 ? 0.5 : -0.5));
        };
        voxels_[i] = {quantize(v.values[i], kValueScale, kValueOffset),
                      quantize(rendering::centralDifference(v, x, y, z, 0), kGradientScale, 0),
                      quantize(rendering::centralDifference(v, x, y, z, 1), kGradientScale, 0),
                      quantize(rendering::centralDifference(v, x, y, z, 2), kGradientScale, 0)};
      }
}

}  // namespace lwv::cpu
