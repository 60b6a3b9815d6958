#include "topology/monotone_paths.hpp"

#include <array>
#include <atomic>

#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {
constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;
}

std::vector<std::uint32_t> monotonePathEnds(const Grid& grid, const std::vector<std::uint8_t>& step,
                                            const CandidateSet& candidates, Direction direction) {
  std::vector<std::uint32_t> end(grid.size(), kUnknown);
  const int shift = direction == Direction::Up ? 0 : 4;
  std::array<std::int64_t, 14> offsets;
  for (int k = 0; k < 14; ++k) offsets[static_cast<std::size_t>(k)] = grid.offset(k);
  // Each walk goes until a vertex whose end is known (or the extremum), then hands the end to
  // every vertex it passed. The result does not depend on which thread walks a path first, so the
  // threads share `end` (two walks may write the same value), in chunks.
  forEachChunk(grid.size(), std::uint64_t{1} << 16, topologyThreads(), [&](std::uint64_t begin, std::uint64_t stop) {
    std::vector<Vertex> walk;
    for (auto v = static_cast<Vertex>(begin); v < stop; ++v) {
      if (std::atomic_ref<std::uint32_t>(end[v]).load(std::memory_order_relaxed) != kUnknown) continue;
      walk.clear();
      Vertex u = v;
      std::uint32_t found;
      while (true) {
        const int k = (step[u] >> shift) & 15;
        if (k == kNoNeighbour) {
          found = candidates.idOf(u);
          walk.push_back(u);
          break;
        }
        walk.push_back(u);
        u = static_cast<Vertex>(std::int64_t{u} + offsets[static_cast<std::size_t>(k)]);
        found = std::atomic_ref<std::uint32_t>(end[u]).load(std::memory_order_relaxed);
        if (found != kUnknown) break;
      }
      for (Vertex w : walk) std::atomic_ref<std::uint32_t>(end[w]).store(found, std::memory_order_relaxed);
    }
  });
  return end;
}

}  // namespace lwv::kernel::topology
