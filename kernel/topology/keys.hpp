// Order-preserving keys read straight from a volume's voxels, for the passes that read many of
// them: unsigned voxels are their own keys, other types go through sortableKey (with its switch).
// With the index as tie-break they give the total order of vertex_order.hpp.
#pragma once

#include <cstdint>

#include <lwv/volume.hpp>

#include "topology/grid.hpp"
#include "topology/vertex_order.hpp"

namespace lwv::kernel::topology {

template <typename T>
struct DirectKey {
  const T* data;
  explicit DirectKey(const lwv::VolumeView& v) : data(static_cast<const T*>(v.data)) {}
  std::uint32_t operator()(Vertex i) const { return data[i]; }
  void prefetch(Vertex i) const { __builtin_prefetch(data + i); }
};

struct GenericKey {
  const lwv::VolumeView* volume;
  explicit GenericKey(const lwv::VolumeView& v) : volume(&v) {}
  std::uint32_t operator()(Vertex i) const { return sortableKey(*volume, i); }
  void prefetch(Vertex i) const {
    __builtin_prefetch(static_cast<const char*>(volume->data) + std::size_t{i} * lwv::bytesPerVoxel(volume->type));
  }
};

/// Calls f(key) with the key reader that fits the volume's type; returns what f returns.
template <typename F>
decltype(auto) withKeys(const lwv::VolumeView& volume, F&& f) {
  switch (volume.type) {
    case lwv::ScalarType::UInt8: return f(DirectKey<std::uint8_t>{volume});
    case lwv::ScalarType::UInt16: return f(DirectKey<std::uint16_t>{volume});
    default: return f(GenericKey{volume});
  }
}

/// The vertex's place in the total order as one number: (key, index).
inline std::uint64_t orderKey(std::uint32_t key, Vertex v) { return (std::uint64_t{key} << 32) | v; }

}  // namespace lwv::kernel::topology
