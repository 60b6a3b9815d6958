#include "topology/link.hpp"

#include <array>
#include <cstdlib>

#include "topology/grid.hpp"

namespace lwv::kernel::topology {

namespace {

// Bit k of adjacency[j]: neighbours j and k of a vertex are neighbours of each other.
std::array<std::uint16_t, 14> linkAdjacency() {
  const auto& d = Grid::neighborDeltas();
  std::array<std::uint16_t, 14> adjacency{};
  for (int j = 0; j < 14; ++j)
    for (int k = 0; k < 14; ++k) {
      if (j == k) continue;
      const int e[3] = {d[k][0] - d[j][0], d[k][1] - d[j][1], d[k][2] - d[j][2]};
      const bool up = e[0] >= 0 && e[1] >= 0 && e[2] >= 0 && e[0] <= 1 && e[1] <= 1 && e[2] <= 1;
      const bool down = e[0] <= 0 && e[1] <= 0 && e[2] <= 0 && e[0] >= -1 && e[1] >= -1 && e[2] >= -1;
      if (up || down) adjacency[static_cast<std::size_t>(j)] |= static_cast<std::uint16_t>(1u << k);
    }
  return adjacency;
}

std::array<std::uint8_t, 1u << 14> connectedMasks() {
  const auto adjacency = linkAdjacency();
  std::array<std::uint8_t, 1u << 14> connected{};
  for (std::uint32_t mask = 0; mask < (1u << 14); ++mask) {
    if (mask == 0) {
      connected[mask] = 1;
      continue;
    }
    // Grow the piece of the lowest member until it stops; connected iff it took every member.
    std::uint32_t piece = mask & (~mask + 1), grown = 0;
    while (piece != grown) {
      grown = piece;
      for (int k = 0; k < 14; ++k)
        if (grown & (1u << k)) piece |= adjacency[static_cast<std::size_t>(k)] & mask;
    }
    if (piece == mask) connected[mask] = 1;
  }
  return connected;
}

std::array<std::uint8_t, 1u << 14> interiorRegularMasks() {
  const auto& connected = linkConnectedTable();
  std::array<std::uint8_t, 1u << 14> regular{};
  for (std::uint32_t upper = 1; upper + 1 < (1u << 14); ++upper)
    regular[upper] = connected[upper] & connected[~upper & 0x3FFFu];
  return regular;
}

}  // namespace

const std::array<std::uint8_t, 1u << 14>& linkConnectedTable() {
  static const std::array<std::uint8_t, 1u << 14> table = connectedMasks();
  return table;
}

const std::array<std::uint8_t, 1u << 14>& interiorRegularTable() {
  static const std::array<std::uint8_t, 1u << 14> table = interiorRegularMasks();
  return table;
}

}  // namespace lwv::kernel::topology
