#include "cell_maxima.hpp"

#include <algorithm>
#include <cmath>

namespace lwv::cpu {

std::uint8_t CellMaxima::levelOf(float value) {
  return static_cast<std::uint8_t>(std::clamp(std::ceil(255.0 * static_cast<double>(value)), 0.0, 255.0));
}

void CellMaxima::spreadOverCells(const lwv::Dims& dims) {
  // Separable: the maximum over {x, x + 1}, then over {y, y + 1}, then {z, z + 1}. At an upper
  // border the "+1" voxel is the voxel itself, as Cell's strides never reach past it there.
  const std::size_t nx = dims[0], ny = dims[1], nz = dims[2];
  auto& m = levels_;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::size_t x = i % nx;
    m[i] = std::max(m[i], m[x + 1 < nx ? i + 1 : i]);
  }
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y + 1 < ny; ++y)
      for (std::size_t x = 0; x < nx; ++x) {
        const std::size_t i = x + nx * (y + ny * z);
        m[i] = std::max(m[i], m[i + nx]);
      }
  const std::size_t slice = nx * ny;
  for (std::size_t i = 0; i + slice < m.size(); ++i) m[i] = std::max(m[i], m[i + slice]);
}

std::uint32_t CellMaxima::levelFor(float transparentBelow) {
  // level ≤ 255 · transparentBelow, and a cell's level ≥ 255 · its maximum: level(cell) < level
  // means maximum < transparentBelow.
  return static_cast<std::uint32_t>(std::clamp(std::floor(255.0 * static_cast<double>(transparentBelow)), 0.0, 256.0));
}

}  // namespace lwv::cpu
