// Order-preserving keys read straight from a volume's voxels, for the passes that read many of
// them: one reader per voxel type, so that the type is switched on once per pass, not per voxel.
// With the index as tie-break they give the total order of vertex_order.hpp.
#pragma once

#include <cstdint>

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

/// The vertex's place in the total order as one number: (key, index).
inline std::uint64_t orderKey(std::uint32_t key, Vertex v) { return (std::uint64_t{key} << 32) | v; }

}  // namespace lwv::kernel::topology
