// The Freudenthal triangulation of a voxel grid: each voxel (vertex) is joined to the 14
// neighbours whose offsets have all components in {0, 1} or all in {0, −1} (the cube split
// along its (1,1,1) diagonal). The PL function on it is what the contour tree describes.
#pragma once

#include <array>
#include <cstdint>

#include <lwv/volume.hpp>

namespace lwv::kernel::topology {

/// Vertex ids are linear voxel indices; grids of up to 2^32 − 1 voxels.
using Vertex = std::uint32_t;
inline constexpr Vertex kNoVertex = 0xFFFFFFFFu;

/// Exact 32-bit division by a fixed divisor with one multiply (Lemire, Kaser & Kurz 2019).
class FastDivider {
 public:
  /// d ≥ 1. (For d = 1 the magic number 2^64 does not fit: m_ = 0 marks it.)
  explicit FastDivider(std::uint32_t d = 1) : m_(d == 1 ? 0 : UINT64_C(0xFFFFFFFFFFFFFFFF) / d + 1) {}
  std::uint32_t divide(std::uint32_t n) const {
    if (m_ == 0) return n;
    // High 64 bits of the 96-bit product m·n, without a 128-bit type.
    const std::uint64_t low = (m_ & 0xFFFFFFFFu) * n, high = (m_ >> 32) * n;
    return static_cast<std::uint32_t>((high + (low >> 32)) >> 32);
  }

 private:
  std::uint64_t m_;
};

class Grid {
 public:
  explicit Grid(const lwv::Dims& dims);

  std::uint32_t size() const { return size_; }
  const lwv::Dims& dims() const { return dims_; }

  /// Calls f(neighbour) for each of the ≤ 14 Freudenthal neighbours of v inside the grid.
  template <typename F>
  void forEachNeighbor(Vertex v, F&& f) const {
    forEachNeighborIndexed(v, [&](int, Vertex u) { f(u); });
  }

  /// Calls f(k, neighbour) for each of the ≤ 14 Freudenthal neighbours of v inside the grid, k
  /// being the neighbour's index in neighborDeltas().
  template <typename F>
  void forEachNeighborIndexed(Vertex v, F&& f) const {
    const auto c = coordinates(v);
    if (inside(c)) {
      for (int k = 0; k < 14; ++k) f(k, static_cast<Vertex>(static_cast<std::int64_t>(v) + offsets_[k]));
      return;
    }
    for (int k = 0; k < 14; ++k) {
      const std::int64_t nx = std::int64_t{c[0]} + delta_[k][0], ny = std::int64_t{c[1]} + delta_[k][1],
                         nz = std::int64_t{c[2]} + delta_[k][2];
      if (nx < 0 || ny < 0 || nz < 0 || nx >= dims_[0] || ny >= dims_[1] || nz >= dims_[2]) continue;
      f(k, static_cast<Vertex>(static_cast<std::int64_t>(v) + offsets_[k]));
    }
  }

  /// True if all 14 neighbours of v lie inside the grid (then neighbour k is v + offset(k)).
  bool isInterior(Vertex v) const { return inside(coordinates(v)); }
  /// The index offset of neighbour k: positive for k < 7, negative for k ≥ 7.
  std::int64_t offset(int k) const { return offsets_[static_cast<std::size_t>(k)]; }

  /// The 14 neighbour offsets (dx, dy, dz).
  static const std::array<std::array<int, 3>, 14>& neighborDeltas();

 private:
  // (x, y, z) of vertex v, by two multiplications instead of divisions.
  std::array<std::uint32_t, 3> coordinates(Vertex v) const {
    const std::uint32_t q = divX_.divide(v);
    const std::uint32_t z = divY_.divide(q);
    return {v - q * dims_[0], q - z * dims_[1], z};
  }
  // Not on the grid's border: all 14 neighbours exist.
  bool inside(const std::array<std::uint32_t, 3>& c) const {
    return c[0] > 0 && c[1] > 0 && c[2] > 0 && c[0] + 1 < dims_[0] && c[1] + 1 < dims_[1] && c[2] + 1 < dims_[2];
  }

  lwv::Dims dims_;
  std::uint32_t size_;
  FastDivider divX_, divY_;
  std::array<std::array<int, 3>, 14> delta_;
  std::array<std::int64_t, 14> offsets_;
};

}  // namespace lwv::kernel::topology
