// The neighbourhood scan's inner loop over many voxels of a row at once (SSE2, the x86-64
// baseline): 16 voxels of bytes, 8 of 16-bit words or 4 of floats per step. For each voxel it
// gives what the one-at-a-time scan gives: the index of its nearest neighbour above and below in
// the total order, and the mask of its neighbours above. The neighbours come by increasing
// offset, so among equal values the lower index wins the step up (strict <) and the higher index
// the step down (≥), as in the total order (value, index). Floats are compared as floats, which
// orders them as their keys do (vertex_order.hpp): −0.0 equals +0.0, and a volume holds no NaN
// (volume.hpp's finalizeVolume replaces or refuses them).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lwv::kernel::topology {

#if defined(__SSE2__)

/// Lanes of T (uint8_t, uint16_t, int16_t, float, or uint32_t refined keys) and the comparisons the scan needs.
template <typename T>
struct Lanes;

template <>
struct Lanes<std::uint8_t> {
  static constexpr int kWidth = 16;
  static __m128i atLeast(__m128i a, __m128i b) { return _mm_cmpeq_epi8(_mm_max_epu8(a, b), a); }  // a ≥ b
  static __m128i broadcast(int v) { return _mm_set1_epi8(static_cast<char>(v)); }
  // Steps of the lanes (up in the low nibble, down in the high), stored as bytes.
  static void storeSteps(std::uint8_t* out, __m128i up, __m128i down) {
    const __m128i steps = _mm_or_si128(up, _mm_and_si128(_mm_slli_epi16(down, 4), broadcast(0xF0)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), steps);
  }
};

template <>
struct Lanes<std::uint16_t> {
  static constexpr int kWidth = 8;
  // SSE2 compares 16-bit lanes as signed: flipping the sign bit orders unsigned values.
  static __m128i atLeast(__m128i a, __m128i b) {
    const __m128i flip = _mm_set1_epi16(static_cast<short>(0x8000));
    return _mm_andnot_si128(_mm_cmpgt_epi16(_mm_xor_si128(b, flip), _mm_xor_si128(a, flip)), _mm_set1_epi16(-1));
  }
  static __m128i broadcast(int v) { return _mm_set1_epi16(static_cast<short>(v)); }
  static void storeSteps(std::uint8_t* out, __m128i up, __m128i down) {
    const __m128i steps = _mm_or_si128(up, _mm_slli_epi16(down, 4));  // ≤ 255 per lane
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_packus_epi16(steps, steps));
  }
};

template <>
struct Lanes<std::int16_t> {
  static constexpr int kWidth = 8;
  static __m128i atLeast(__m128i a, __m128i b) { return _mm_andnot_si128(_mm_cmpgt_epi16(b, a), _mm_set1_epi16(-1)); }
  static __m128i broadcast(int v) { return _mm_set1_epi16(static_cast<short>(v)); }
  static void storeSteps(std::uint8_t* out, __m128i up, __m128i down) { Lanes<std::uint16_t>::storeSteps(out, up, down); }
};

template <>
struct Lanes<float> {
  static constexpr int kWidth = 4;
  static __m128i atLeast(__m128i a, __m128i b) {
    return _mm_castps_si128(_mm_cmpge_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b)));
  }
  static __m128i broadcast(int v) { return _mm_set1_epi32(v); }
  static void storeSteps(std::uint8_t* out, __m128i up, __m128i down) {
    const __m128i words = _mm_packs_epi32(_mm_or_si128(up, _mm_slli_epi32(down, 4)), _mm_setzero_si128());
    const int bytes = _mm_cvtsi128_si32(_mm_packus_epi16(words, words));  // ≤ 255 per lane
    std::memcpy(out, &bytes, 4);
  }
};

/// Refined keys (plateau_order.hpp): unsigned 32-bit lanes.
template <>
struct Lanes<std::uint32_t> {
  static constexpr int kWidth = 4;
  // SSE2 compares 32-bit lanes as signed: flipping the sign bit orders unsigned values.
  static __m128i atLeast(__m128i a, __m128i b) {
    const __m128i flip = _mm_set1_epi32(static_cast<int>(0x80000000u));
    return _mm_andnot_si128(_mm_cmpgt_epi32(_mm_xor_si128(b, flip), _mm_xor_si128(a, flip)), _mm_set1_epi32(-1));
  }
  static __m128i broadcast(int v) { return _mm_set1_epi32(v); }
  static void storeSteps(std::uint8_t* out, __m128i up, __m128i down) { Lanes<float>::storeSteps(out, up, down); }
};

/// Scans the kWidth voxels from `v` (all with 14 neighbours); `offsets` by neighbour index,
/// `byOffset` the neighbour indices by increasing offset, `none` the index for no step. Writes
/// the steps to step[v …] and the masks of neighbours above to `upper`.
template <typename T>
inline void scanLanes(const T* data, std::uint32_t v, const std::array<std::int64_t, 14>& offsets,
                      const std::array<int, 14>& byOffset, int none, std::uint8_t* step,
                      std::array<std::uint16_t, Lanes<T>::kWidth>& upper) {
  using L = Lanes<T>;
  const __m128i all = _mm_set1_epi8(-1);
  const auto select = [](__m128i mask, __m128i yes, __m128i no) {
    return _mm_or_si128(_mm_and_si128(mask, yes), _mm_andnot_si128(mask, no));
  };
  const __m128i self = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + v));
  // The mask of neighbours above, bits 0–7 and 8–13 (bytes hold 8 bits a lane).
  __m128i upperLow = _mm_setzero_si128(), upperHigh = _mm_setzero_si128();
  __m128i upValue = _mm_setzero_si128(), upK = L::broadcast(none), hasUp = _mm_setzero_si128();
  __m128i downValue = _mm_setzero_si128(), downK = L::broadcast(none), hasDown = _mm_setzero_si128();
  for (const int k : byOffset) {
    const std::int64_t offset = offsets[static_cast<std::size_t>(k)];
    const __m128i n = _mm_loadu_si128(reinterpret_cast<const __m128i*>(data + v + offset));
    // Above: greater, or equal at a higher index (positive offset).
    const __m128i above = offset > 0 ? L::atLeast(n, self) : _mm_andnot_si128(L::atLeast(self, n), all);
    if constexpr (sizeof(T) == 1) {
      const __m128i bit = _mm_and_si128(above, L::broadcast(1 << (k & 7)));
      if (k < 8) upperLow = _mm_or_si128(upperLow, bit);
      else upperHigh = _mm_or_si128(upperHigh, bit);
    } else {
      upperLow = _mm_or_si128(upperLow, _mm_and_si128(above, L::broadcast(1 << k)));
    }
    const __m128i kVector = L::broadcast(k);
    // Nearer above: no step yet, or a smaller value (n < upValue ⇔ not n ≥ upValue).
    const __m128i takeUp = _mm_and_si128(above, _mm_andnot_si128(_mm_and_si128(hasUp, L::atLeast(n, upValue)), all));
    upValue = select(takeUp, n, upValue);
    upK = select(takeUp, kVector, upK);
    hasUp = _mm_or_si128(hasUp, above);
    // Nearer below: no step yet, or a value ≥ downValue.
    const __m128i below = _mm_andnot_si128(above, all);
    const __m128i takeDown = _mm_and_si128(below, _mm_or_si128(L::atLeast(n, downValue), _mm_andnot_si128(hasDown, all)));
    downValue = select(takeDown, n, downValue);
    downK = select(takeDown, kVector, downK);
    hasDown = _mm_or_si128(hasDown, below);
  }
  L::storeSteps(step + v, upK, downK);  // `none` already where there is no step
  if constexpr (sizeof(T) == 1) {
    // Lane i's two bytes side by side: its 16-bit mask.
    _mm_storeu_si128(reinterpret_cast<__m128i*>(upper.data()), _mm_unpacklo_epi8(upperLow, upperHigh));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(upper.data() + 8), _mm_unpackhi_epi8(upperLow, upperHigh));
  } else if constexpr (sizeof(T) == 2) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(upper.data()), upperLow);
  } else {
    _mm_storel_epi64(reinterpret_cast<__m128i*>(upper.data()), _mm_packs_epi32(upperLow, upperLow));  // < 2^14
  }
}

#endif

}  // namespace lwv::kernel::topology
