// A synthetic scan for the benchmarks of big volumes (issue 28), made rather than stored so that
// the repository stays small: a coarse grid of random values, smoothed and upsampled trilinearly
// to n³ (as the upsampled angiography), its upper tail stretched into bright vessel-like
// blobs on a dark, gently varying background. uint8, deterministic for a seed.
#pragma once

#include <cstdint>

#include "core/volume/volume.hpp"

namespace lwv::cli {

kernel::Volume syntheticVolume(std::uint32_t n, std::uint32_t seed = 1);

}  // namespace lwv::cli
