#include "commands/synthetic_volume.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/memory/memory_guard.hpp"
#include "topology/parallel.hpp"

namespace lwv::cli {

namespace {

constexpr std::uint32_t kCoarse = 20;  // coarse cells per axis: features of about n / 20 voxels

// Random values on the coarse grid, box-smoothed twice along each axis (features, not noise).
std::vector<float> coarseField(std::uint32_t seed) {
  const std::uint32_t c = kCoarse + 1;
  std::vector<float> f(std::size_t{c} * c * c);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  for (auto& v : f) v = unit(random);
  const auto at = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) -> float& { return f[x + c * (y + c * z)]; };
  for (int pass = 0; pass < 2; ++pass)
    for (int axis = 0; axis < 3; ++axis) {
      const std::vector<float> before = f;
      for (std::uint32_t z = 0; z < c; ++z)
        for (std::uint32_t y = 0; y < c; ++y)
          for (std::uint32_t x = 0; x < c; ++x) {
            std::uint32_t p[3] = {x, y, z};
            float sum = 0;
            for (int d = -1; d <= 1; ++d) {
              std::uint32_t q[3] = {x, y, z};
              q[axis] = static_cast<std::uint32_t>(std::clamp<int>(static_cast<int>(p[axis]) + d, 0, static_cast<int>(c) - 1));
              sum += before[q[0] + c * (q[1] + c * q[2])];
            }
            at(x, y, z) = sum / 3.f;
          }
    }
  return f;
}

}  // namespace

kernel::Volume syntheticVolume(std::uint32_t n, std::uint32_t seed) {
  const std::vector<float> coarse = coarseField(seed);
  kernel::Volume v;
  v.dims = {n, n, n};
  v.type = lwv::ScalarType::UInt8;
  kernel::memory::ensureFits("the synthetic volume", "generating it", v.size());
  v.bytes.resize(v.size());
  const std::uint32_t c = kCoarse + 1;
  const float scale = static_cast<float>(kCoarse) / static_cast<float>(std::max<std::uint32_t>(n - 1, 1));
  auto* out = reinterpret_cast<std::uint8_t*>(v.bytes.data());
  kernel::topology::forEachChunk(n, 1, kernel::topology::topologyThreads(), [&](std::uint64_t z0, std::uint64_t z1) {
    for (std::uint64_t z = z0; z < z1; ++z)
      for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
          const float p[3] = {x * scale, y * scale, static_cast<float>(z) * scale};
          std::uint32_t i[3];
          float t[3];
          for (int a = 0; a < 3; ++a) {
            i[a] = std::min(static_cast<std::uint32_t>(p[a]), kCoarse - 1);
            t[a] = p[a] - static_cast<float>(i[a]);
          }
          float s = 0;
          for (int k = 0; k < 8; ++k) {
            const std::uint32_t q[3] = {i[0] + (k & 1), i[1] + ((k >> 1) & 1), i[2] + ((k >> 2) & 1)};
            const float w = ((k & 1) ? t[0] : 1 - t[0]) * ((k & 2) ? t[1] : 1 - t[1]) * ((k & 4) ? t[2] : 1 - t[2]);
            s += w * coarse[q[0] + c * (q[1] + c * q[2])];
          }
          // The smoothed field lies near 0.5: its upper tail becomes the bright structures.
          const float bright = std::clamp((s - 0.56f) / 0.08f, 0.f, 1.f);
          const float background = 20.f + 30.f * s;
          out[x + std::size_t{n} * (y + std::size_t{n} * z)] =
              static_cast<std::uint8_t>(std::lround(background + (230.f - background) * bright));
        }
  });
  kernel::finalizeVolume(v, kernel::NonFinitePolicy::Replace, "the synthetic volume");
  return v;
}

}  // namespace lwv::cli
