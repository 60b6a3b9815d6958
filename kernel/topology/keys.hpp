// Order-preserving keys read straight from a volume's voxels, for the passes that read many of
// them: one reader per voxel type, so that the type is switched on once per pass, not per voxel.
// With the index as tie-break they give the total order of vertex_order.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include <lwv/volume.hpp>

#include "topology/grid.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

/// The keys of a volume whose voxels are of type T (uint8_t, uint16_t, int16_t or float).
template <typename T>
struct DirectKey {
  using Value = T;
  const T* data;
  explicit DirectKey(const lwv::VolumeView& v) : data(static_cast<const T*>(v.data)) {}
  std::uint32_t operator()(Vertex i) const { return keyOfValue(data[i]); }
  void prefetch(Vertex i) const { __builtin_prefetch(data + i); }
};

/// The keys of a volume whose plateaus are ordered by geometry (plateau_order.hpp), 16 or 32 bits.
template <typename T>
struct RefinedKey {
  using Value = T;
  const T* data;
  std::uint32_t operator()(Vertex i) const { return data[i]; }
  void prefetch(Vertex i) const { __builtin_prefetch(data + i); }
};

/// What the total order reads: the volume's values, or refined keys where plateaus were ordered
/// by geometry (then the index breaks only the ties those leave).
struct OrderKeys {
  OrderKeys(const lwv::VolumeView& v, const std::uint32_t* refinedKeys = nullptr, const std::uint16_t* narrowKeys = nullptr)
      : volume(v), refined(refinedKeys), refined16(narrowKeys) {}
  lwv::VolumeView volume;
  const std::uint32_t* refined;
  const std::uint16_t* refined16;
};

/// Calls f(key) with the key reader that fits the volume's type; returns what f returns.
template <typename F>
decltype(auto) withKeys(const lwv::VolumeView& volume, F&& f) {
  switch (volume.type) {
    case lwv::ScalarType::UInt8: return f(DirectKey<std::uint8_t>{volume});
    case lwv::ScalarType::UInt16: return f(DirectKey<std::uint16_t>{volume});
    case lwv::ScalarType::Int16: return f(DirectKey<std::int16_t>{volume});
    case lwv::ScalarType::Float32: break;
  }
  return f(DirectKey<float>{volume});
}

/// Calls f(key) with the reader of the order's keys: refined ones where there are.
template <typename F>
decltype(auto) withKeys(const OrderKeys& keys, F&& f) {
  if (keys.refined16) return f(RefinedKey<std::uint16_t>{keys.refined16});
  if (keys.refined) return f(RefinedKey<std::uint32_t>{keys.refined});
  return withKeys(keys.volume, f);
}

/// The vertex's place in the total order as one number: (key, index).
inline std::uint64_t orderKey(std::uint32_t key, Vertex v) { return (std::uint64_t{key} << 32) | v; }

/// Where in `vertices` its lowest and its highest vertex in the total order are (0 if empty).
struct Extremes {
  std::uint32_t lowest = 0, highest = 0;
};
inline Extremes extremesOf(const OrderKeys& keys, const std::vector<Vertex>& vertices) {
  return withKeys(keys, [&](auto key) {
    Extremes e;
    std::uint64_t lowest = ~std::uint64_t{0}, highest = 0;
    for (std::uint32_t k = 0; k < vertices.size(); ++k) {
      const std::uint64_t at = orderKey(key(vertices[k]), vertices[k]);
      if (at < lowest) lowest = at, e.lowest = k;
      if (at > highest) highest = at, e.highest = k;
    }
    return e;
  });
}

}  // namespace lwv::kernel::topology
