#include "topology/candidates.hpp"

namespace lwv::kernel::topology {

CandidateSet::CandidateSet(std::vector<Vertex> vertices, std::uint32_t gridSize) : vertices_(std::move(vertices)) {
  const std::size_t words = (std::size_t{gridSize} + 63) / 64;
  bits_.assign(words, 0);
  before_.assign(words, 0);
  for (Vertex v : vertices_) bits_[v >> 6] |= std::uint64_t{1} << (v & 63);
  std::uint32_t count = 0;
  for (std::size_t w = 0; w < words; ++w) {
    before_[w] = count;
    count += static_cast<std::uint32_t>(__builtin_popcountll(bits_[w]));
  }
}

}  // namespace lwv::kernel::topology
