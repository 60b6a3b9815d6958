// The total order on vertices that makes the PL function injective (simulation of simplicity):
// u < v iff value(u) < value(v), or the values are equal and u's index is smaller. −0.0 and +0.0
// are the same value. Plateaus thereby become ramps in index order.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

/// An order-preserving unsigned key of a finite float: −0.0 and +0.0 get the same key.
inline std::uint32_t floatKey(float f) {
  if (f == 0.0f) f = 0.0f;  // −0.0 → +0.0
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

/// The key of one value of a voxel type: order-preserving, unsigned.
inline std::uint32_t keyOfValue(std::uint8_t v) { return v; }
inline std::uint32_t keyOfValue(std::uint16_t v) { return v; }
inline std::uint32_t keyOfValue(std::int16_t v) { return static_cast<std::uint32_t>(v + 32768); }
inline std::uint32_t keyOfValue(float v) { return floatKey(v); }

/// An order-preserving unsigned key of voxel i's value: key(a) < key(b) iff value a < value b.
std::uint32_t sortableKey(const lwv::VolumeView& volume, std::size_t i);

/// True if vertex a comes before vertex b in the total (value, index) order.
inline bool precedes(const lwv::VolumeView& volume, Vertex a, Vertex b) {
  const std::uint32_t ka = sortableKey(volume, a), kb = sortableKey(volume, b);
  return ka < kb || (ka == kb && a < b);
}

/// 0 … keys.size() − 1 ordered by key, ties in index order: a stable LSD radix sort, 8 bits a
/// pass, skipping the passes whose digit all keys share (one pass for 8-bit data, two for 16).
std::vector<std::uint32_t> sortByKey(const std::vector<std::uint32_t>& keys);

/// All vertices in ascending order.
std::vector<Vertex> sortVertices(const lwv::VolumeView& volume);

}  // namespace lwv::kernel::topology
