// The interactive path's voxels: each voxel's normalized scalar and its precomputed gradient,
// quantized to 16 bits each and side by side, 8 bytes per voxel (the float scalars and gradients
// take 16). A sample's 8 corners come from 4 pairs of adjacent loads, and one 4-wide trilinear
// interpolation (SSE2 on x86-64, NEON on ARM, through GCC vector types) gives the scalar and the
// gradient together. Quantization: the scalar to 1/65535 of the value range (exact for 8-bit
// data: v/255 = 257·v/65535), each gradient component to 1/32767 of its largest possible size.
// It is a speed knob like the others: `lwv bench render` measures it against the reference.
#pragma once

#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "volume_sampler.hpp"

namespace lwv::cpu {

using Float4 = float __attribute__((vector_size(16)));
using Short4 = std::int16_t __attribute__((vector_size(8)));

struct alignas(8) PackedVoxel {
  std::int16_t value;       // round(65535 · scalar) − 32768
  std::int16_t gx, gy, gz;  // round(32767 · gradient), the gradient in normalized value per voxel step (|g| ≤ 1)
};

class PackedVoxels {
 public:
  static constexpr float kValueScale = 65535.f, kValueOffset = 32768.f, kGradientScale = 32767.f;

  bool empty() const { return voxels_.empty(); }
  void clear() { std::vector<PackedVoxel>().swap(voxels_); }
  std::uint64_t bytes() const { return voxels_.size() * sizeof(PackedVoxel); }

  /// The scalars and their central differences (rendering::centralDifference).
  void build(const rendering::SampledVolume& v);

  /// Scalar and gradient at the cell's position, {value, gx, gy, gz}, in the stored units:
  /// `decode` turns them into the normalized scalar and the gradient per voxel step.
  [[gnu::always_inline]] Float4 trilinear(const rendering::Cell<float>& c) const {
    const PackedVoxel* p = voxels_.data() + c.base;
    const auto at = [&](std::size_t offset) { return widen(p + offset); };
    const auto lerp = [](Float4 a, Float4 b, float f) { return a + f * (b - a); };
    const Float4 c00 = lerp(at(0), at(c.sx), c.fx);
    const Float4 c10 = lerp(at(c.sy), at(c.sy + c.sx), c.fx);
    const Float4 c01 = lerp(at(c.sz), at(c.sz + c.sx), c.fx);
    const Float4 c11 = lerp(at(c.sz + c.sy), at(c.sz + c.sy + c.sx), c.fx);
    return lerp(lerp(c00, c10, c.fy), lerp(c01, c11, c.fy), c.fz);
  }
  // The 4 int16 of a voxel as floats. GCC scalarizes __builtin_convertvector here, so SSE2 says
  // it in 4 instructions: sign-extend by unpacking against itself and shifting, then convert.
  [[gnu::always_inline]] static Float4 widen(const PackedVoxel* v) {
#if defined(__SSE2__)
    const __m128i q = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(v));
    return reinterpret_cast<Float4>(_mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(q, q), 16)));
#else
    Short4 r;
    __builtin_memcpy(&r, v, sizeof r);
    return __builtin_convertvector(r, Float4);
#endif
  }

  static Float4 decode(Float4 q) {
    const Float4 scale = {1.f / kValueScale, 1.f / kGradientScale, 1.f / kGradientScale, 1.f / kGradientScale};
    const Float4 offset = {kValueOffset, 0.f, 0.f, 0.f};
    return (q + offset) * scale;
  }

 private:
  std::vector<PackedVoxel> voxels_;
};

}  // namespace lwv::cpu
