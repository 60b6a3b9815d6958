#include "topology/grid.hpp"

#include "core/common/input_error.hpp"

namespace lwv::kernel::topology {

const std::array<std::array<int, 3>, 14>& Grid::neighborDeltas() {
  static const std::array<std::array<int, 3>, 14> deltas{{{1, 0, 0},
                                                          {0, 1, 0},
                                                          {0, 0, 1},
                                                          {1, 1, 0},
                                                          {1, 0, 1},
                                                          {0, 1, 1},
                                                          {1, 1, 1},
                                                          {-1, 0, 0},
                                                          {0, -1, 0},
                                                          {0, 0, -1},
                                                          {-1, -1, 0},
                                                          {-1, 0, -1},
                                                          {0, -1, -1},
                                                          {-1, -1, -1}}};
  return deltas;
}

Grid::Grid(const lwv::Dims& dims) : dims_(dims), divX_(dims[0]), divY_(dims[1]), delta_(neighborDeltas()) {
  const std::uint64_t n = lwv::voxelCount(dims);
  if (n == 0 || n >= kNoVertex)
    throw InputError("volume", "topology needs 1 to 2^32 − 2 voxels, this grid has " + std::to_string(n));
  size_ = static_cast<std::uint32_t>(n);
  for (int k = 0; k < 14; ++k)
    offsets_[k] = delta_[k][0] + std::int64_t{dims[0]} * (delta_[k][1] + std::int64_t{dims[1]} * delta_[k][2]);
}

}  // namespace lwv::kernel::topology
