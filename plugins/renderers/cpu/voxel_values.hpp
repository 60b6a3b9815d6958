// Where the ray marcher reads a voxel's normalized scalar: the renderer's float copy (the float
// layout, 4 B per voxel of its own), or the scene's own voxels in place (the compact layout, none:
// issue 28). Every reader gives the same float for a voxel as the copy holds — the 8- and 16-bit
// readers look it up in rendering::normalizedTableOf, made once — so that the layouts give
// identical images; the interpolation is the same code for all (trilinearOf).
#pragma once

#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "volume_sampler.hpp"

namespace lwv::cpu {

/// The float layout: the renderer's normalized copy.
struct FloatCopy {
  const float* values;
  float operator[](std::size_t i) const { return values[i]; }
};

/// 8- or 16-bit voxels in place, through the table of their normalized values (int16 is read as
/// its 16 bits, the table indexed accordingly).
template <typename Code>
struct LookupValues {
  const Code* codes;
  const float* table;  // 2^(8·sizeof(Code)) entries
  float operator[](std::size_t i) const { return table[codes[i]]; }
};

/// float32 voxels in place, normalized as sampleScene does (in double, then rounded to float).
struct InPlaceFloats {
  lwv::VolumeView view;
  float operator[](std::size_t i) const { return static_cast<float>(view.normalize(static_cast<const float*>(view.data)[i])); }
};

/// Trilinear interpolation over a cell (rendering::trilinearLerps, the CUDA kernels' too), so that
/// a reader giving the same floats gives the same result.
template <typename Real, typename Values>
[[gnu::always_inline]] inline Real trilinearOf(const Values& f, const rendering::Cell<Real>& c) {
  return c.interpolate(f);
}

}  // namespace lwv::cpu
