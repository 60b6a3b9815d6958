#include "splits/branch_cut.hpp"

#include <array>
#include <limits>
#include <stdexcept>

namespace lwv::kernel {

namespace {

// One byte per voxel of a grid padded by one voxel on every face, so that a neighbour step never
// leaves the grid and the growth reads nothing but this array.
enum State : std::uint8_t { kBlocked = 0, kFree, kKnife, kPositive, kNegative };

struct PaddedGrid {
  explicit PaddedGrid(const lwv::Dims& d) : dims(d), nx(d[0] + 2ull), nxy(nx * (d[1] + 2ull)), state(nxy * (d[2] + 2ull), kBlocked) {}

  std::uint64_t padded(std::uint64_t x, std::uint64_t y, std::uint64_t z) const { return (x + 1) + nx * (y + 1) + nxy * (z + 1); }
  std::array<std::uint64_t, 3> coordinates(std::uint64_t voxel) const {
    return {voxel % dims[0], (voxel / dims[0]) % dims[1], voxel / (std::uint64_t{dims[0]} * dims[1])};
  }
  std::uint64_t paddedOf(std::uint64_t voxel) const {
    const auto c = coordinates(voxel);
    return padded(c[0], c[1], c[2]);
  }

  lwv::Dims dims;
  std::uint64_t nx, nxy;
  std::vector<std::uint8_t> state;
};

void markRegion(PaddedGrid& grid, const CutRegion& region) {
  const lwv::Dims& d = region.labels.dims;
  std::uint64_t i = 0;
  for (std::uint64_t z = 0; z < d[2]; ++z)
    for (std::uint64_t y = 0; y < d[1]; ++y) {
      std::uint8_t* row = grid.state.data() + grid.padded(0, y, z);
      for (std::uint64_t x = 0; x < d[0]; ++x, ++i)
        if (region.labels.data[i] == region.branch && region.contains(i)) row[x] = kFree;
    }
}

/// The voxels beside the knife, each marked with its side: the first front of the growth.
std::vector<std::uint64_t> seedsBesideKnife(PaddedGrid& grid, const std::vector<std::uint64_t>& knife, const SideOf& sideOf) {
  std::vector<std::uint64_t> front;
  const lwv::Dims& d = grid.dims;
  for (std::uint64_t k : knife) {
    if (grid.state[grid.paddedOf(k)] != kKnife) continue;
    const auto c = grid.coordinates(k);
    for (int axis = 0; axis < 3; ++axis)
      for (int step : {-1, 1}) {
        auto n = c;
        if ((step < 0 && n[axis] == 0) || (step > 0 && n[axis] + 1 >= d[axis])) continue;
        n[axis] += static_cast<std::uint64_t>(step);
        const std::uint64_t p = grid.padded(n[0], n[1], n[2]);
        if (grid.state[p] != kFree) continue;
        const std::uint64_t voxel = n[0] + std::uint64_t{d[0]} * (n[1] + std::uint64_t{d[1]} * n[2]);
        grid.state[p] = sideOf(voxel) > 0 ? kPositive : kNegative;
        front.push_back(p);
      }
  }
  return front;
}

/// Level by level, both sides at once: a voxel joins the side that reaches it first.
void grow(PaddedGrid& grid, std::vector<std::uint64_t> front) {
  const std::array<std::int64_t, 6> offsets{-1, 1, -static_cast<std::int64_t>(grid.nx), static_cast<std::int64_t>(grid.nx),
                                            -static_cast<std::int64_t>(grid.nxy), static_cast<std::int64_t>(grid.nxy)};
  std::uint8_t* state = grid.state.data();
  std::vector<std::uint64_t> next;
  while (!front.empty()) {
    next.clear();
    for (std::uint64_t v : front) {
      const std::uint8_t side = state[v];
      for (std::int64_t o : offsets) {
        const std::uint64_t n = v + static_cast<std::uint64_t>(o);
        if (state[n] != kFree) continue;
        state[n] = side;
        next.push_back(n);
      }
    }
    front.swap(next);
  }
}

}  // namespace

BranchCut cutBranch(const CutRegion& region, const std::vector<std::uint64_t>& knife, const SideOf& sideOf) {
  const lwv::LabelView& labels = region.labels;
  PaddedGrid grid(labels.dims);
  markRegion(grid, region);
  for (std::uint64_t k : knife) {
    if (k >= labels.size()) throw std::out_of_range("a knife voxel outside the grid");
    std::uint8_t& s = grid.state[grid.paddedOf(k)];
    if (s == kFree) s = kKnife;
  }
  grow(grid, seedsBesideKnife(grid, knife, sideOf));
  for (std::uint64_t k : knife) {  // the knife itself: each voxel on its own side of the surface
    std::uint8_t& s = grid.state[grid.paddedOf(k)];
    if (s == kKnife) s = sideOf(k) > 0 ? kPositive : kNegative;
  }
  BranchCut cut;
  const lwv::Dims& d = labels.dims;
  std::uint64_t i = 0;
  for (std::uint64_t z = 0; z < d[2]; ++z)
    for (std::uint64_t y = 0; y < d[1]; ++y) {
      const std::uint8_t* row = grid.state.data() + grid.padded(0, y, z);
      for (std::uint64_t x = 0; x < d[0]; ++x, ++i) {
        if (row[x] == kBlocked) continue;  // not in the region
        (row[x] == kPositive ? cut.positive : row[x] == kNegative ? cut.negative : cut.unreached).push_back(i);
      }
    }
  return cut;
}

}  // namespace lwv::kernel
