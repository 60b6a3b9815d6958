// The topology passes over the grid split it into one contiguous slab per core (both cores of
// the machines this is tuned on; at most 16), or into chunks handed out to the cores as they
// finish. Passes whose results do not depend on the order
// of work share their arrays through relaxed atomic_ref (plain loads and stores on x86).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace lwv::kernel::topology {

inline unsigned topologyThreads() { return std::clamp(std::thread::hardware_concurrency(), 1u, 16u); }

/// Runs f(slab, begin, end) on `slabs` contiguous parts of [0, count), the calling thread
/// taking slab 0; returns when all are done.
template <typename F>
void forEachSlab(std::uint64_t count, unsigned slabs, F&& f) {
  slabs = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(slabs, count)));
  std::vector<std::thread> pool;
  for (unsigned s = 1; s < slabs; ++s)
    pool.emplace_back([&f, s, slabs, count] { f(s, count * s / slabs, count * (s + 1) / slabs); });
  f(0u, std::uint64_t{0}, count / slabs);
  for (auto& t : pool) t.join();
}

/// Runs f(begin, end) on the chunks [i·chunk, (i + 1)·chunk) ∩ [0, count), handed out one at a
/// time to `threads` threads (the calling thread among them), in index order or `backwards`
/// (the last chunk first), for passes whose result does not depend on the order of work: a pass
/// whose cost varies across the grid (a noisy region in one half of a scan) keeps every core busy
/// to the end. Returns when all are done.
template <typename F>
void forEachChunkInOrder(std::uint64_t count, std::uint64_t chunk, unsigned threads, bool backwards, F&& f) {
  chunk = std::max<std::uint64_t>(chunk, 1);
  const std::uint64_t chunks = (count + chunk - 1) / chunk;
  std::atomic<std::uint64_t> next{0};
  const auto work = [&] {
    for (std::uint64_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      const std::uint64_t c = backwards ? chunks - 1 - i : i;
      f(c * chunk, std::min(count, (c + 1) * chunk));
    }
  };
  threads = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(threads, chunks)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

/// Chunks for a pass over a grid of `count` voxels that walks between neighbours: about 16 of
/// them (so that a thread's walks mostly stay in the slices it did last, in its own cache, while
/// the cores still share the work evenly), and at least 64 Ki voxels.
inline std::uint64_t walkChunk(std::uint64_t count) { return std::max<std::uint64_t>(std::uint64_t{1} << 16, count / 16); }

template <typename F>
void forEachChunk(std::uint64_t count, std::uint64_t chunk, unsigned threads, F&& f) {
  forEachChunkInOrder(count, chunk, threads, false, f);
}

/// The chunks from the last to the first: for walks that go towards higher indices, such as the
/// steps up inside a plateau (ties go to the higher index), which then meet vertices that are
/// done already.
template <typename F>
void forEachChunkBackwards(std::uint64_t count, std::uint64_t chunk, unsigned threads, F&& f) {
  forEachChunkInOrder(count, chunk, threads, true, f);
}

}  // namespace lwv::kernel::topology
