#include "topology/monotone_paths.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

#include "topology/neighbourhood_scan.hpp"
#include "topology/parallel.hpp"

namespace lwv::kernel::topology {

namespace {

constexpr std::uint32_t kUnknown = 0xFFFFFFFFu;

// The walks of one direction (the nibble of `step` at `shift`).
class Walker {
 public:
  Walker(const Grid& grid, const std::vector<std::uint8_t>& step, const CandidateSet& candidates,
         const Extrema& extrema, int shift, PathEnds& end)
      : step_(step.data()), candidates_(candidates), numberOf_(extrema.numberOf.data()), shift_(shift), end_(end.data()) {
    for (int k = 0; k < 14; ++k) offsets_[static_cast<std::size_t>(k)] = grid.offset(k);
    offsets_[kNoNeighbour] = 0;
  }

  // Walks from v until a vertex whose end is known (or the extremum), then walks the same way
  // again handing the end to every vertex it passed: no list of the passed vertices to keep.
  void resolve(Vertex v) const {
    if (load(v) != kUnknown) return;
    Vertex u = v;
    std::uint32_t found;
    while (true) {
      const int k = (step_[u] >> shift_) & 15;
      if (k == kNoNeighbour) {
        // Every extremum is a numbered candidate; else the walks below would never end.
        if (!candidates_.contains(u) || (found = numberOf_[candidates_.idOf(u)]) == kUnknown)
          throw std::logic_error("topology: an extremum is not a numbered contour-tree candidate");
        break;
      }
      u = static_cast<Vertex>(std::int64_t{u} + offsets_[static_cast<std::size_t>(k)]);
      if ((found = load(u)) != kUnknown) break;
    }
    for (u = v; load(u) == kUnknown;) {
      store(u, found);
      u = static_cast<Vertex>(std::int64_t{u} + offsets_[static_cast<std::size_t>((step_[u] >> shift_) & 15)]);
    }
  }

  // Most vertices step to one whose end is known (75–90 % of them on the CTs), or are done
  // already, and then so is the one they step to (a walk hands its end down the whole path, a
  // row block gets it from the voxel its row steps to): either way they take that one's end,
  // without a branch on whether they were done, which the predictor cannot guess. (Under the
  // other thread's walks a vertex may be done before the one it steps to; it then walks, and
  // finds itself done.) The rest walk.
  void visit(Vertex v) const {
    const auto k = static_cast<std::size_t>((step_[v] >> shift_) & 15);
    const auto next = static_cast<Vertex>(std::int64_t{v} + offsets_[k]);
    const std::uint32_t end = load(next);  // an extremum steps to itself
    if (end != kUnknown) return store(v, end);
    resolve(v);
  }

  /// The vertices [first, last) get the end of `from`, which is known.
  void fill(Vertex first, Vertex last, Vertex from) const {
    const std::uint32_t found = load(from);
    for (Vertex u = first; u < last; ++u) store(u, found);
  }

 private:
  std::uint32_t load(Vertex v) const { return std::atomic_ref<std::uint32_t>(end_[v]).load(std::memory_order_relaxed); }
  void store(Vertex v, std::uint32_t e) const {
    std::atomic_ref<std::uint32_t>(end_[v]).store(e, std::memory_order_relaxed);
  }

  const std::uint8_t* step_;
  const CandidateSet& candidates_;
  const std::uint32_t* numberOf_;
  int shift_;
  std::uint32_t* end_;
  std::array<std::int64_t, 16> offsets_{};
};

}  // namespace

MonotonePathEnds monotonePathEnds(const Grid& grid, const std::vector<std::uint8_t>& step, const CandidateSet& candidates,
                                  const Extrema& extrema) {
  // Both arrays marked unknown on all cores (a fill of 8 bytes a voxel on one core, page faults
  // and all, cost a sixth of the walks that follow).
  MonotonePathEnds ends;
  ends.maximumOf.resize(grid.size());
  ends.minimumOf.resize(grid.size());
  forEachSlab(grid.size(), topologyThreads(), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    std::fill(ends.maximumOf.begin() + static_cast<std::ptrdiff_t>(begin), ends.maximumOf.begin() + static_cast<std::ptrdiff_t>(end), kUnknown);
    std::fill(ends.minimumOf.begin() + static_cast<std::ptrdiff_t>(begin), ends.minimumOf.begin() + static_cast<std::ptrdiff_t>(end), kUnknown);
  });
  const Walker up(grid, step, candidates, extrema, 0, ends.maximumOf),
      down(grid, step, candidates, extrema, 4, ends.minimumOf);
  // The result does not depend on which thread walks a path first, so the threads share the
  // arrays (two walks may write the same value), in chunks. Inside a plateau (a CT's air: most of
  // the chest's and the bonsai's voxels) ties go by index, so the steps up lead to higher indices
  // and the steps down to lower ones: the walks down go through the grid forwards and those up
  // backwards, and there each walk meets a vertex that is done after one step. (Both forwards,
  // the first walk up in a plateau crossed all of it, on both cores at once.)
  const std::uint64_t chunk = walkChunk(grid.size());
  // A block of voxels that all step along their row to the one just done (a plateau's row) takes
  // that one's end at once.
  const std::uint8_t* steps = step.data();
  forEachChunk(grid.size(), chunk, topologyThreads(), [&](std::uint64_t begin, std::uint64_t stop) {
    for (auto v = static_cast<Vertex>(begin); v < stop;) {
      if (v > begin && v + kRowBlock <= stop && blockStepsAlongRow(steps + v, false)) {
        down.fill(v, v + kRowBlock, v - 1);
        v += kRowBlock;
      } else {
        down.visit(v++);
      }
    }
  });
  forEachChunkBackwards(grid.size(), chunk, topologyThreads(), [&](std::uint64_t begin, std::uint64_t stop) {
    for (auto v = static_cast<Vertex>(stop); v > begin;) {  // v: the voxel done last
      if (v < stop && v >= begin + kRowBlock && blockStepsAlongRow(steps + v - kRowBlock, true)) {
        up.fill(v - kRowBlock, v, v);
        v -= kRowBlock;
      } else {
        up.visit(--v);
      }
    }
  });
  return ends;
}

}  // namespace lwv::kernel::topology
