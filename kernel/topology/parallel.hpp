// The topology passes over the grid split it into one contiguous slab per core (both cores of
// the machines this is tuned on; at most 16), or into chunks handed out to the cores as they
// finish. Passes whose results do not depend on the order
// of work share their arrays through relaxed atomic_ref (plain loads and stores on x86). What a
// part throws (std::bad_alloc of a large volume, a broken invariant) reaches the caller once all
// threads are joined, instead of ending the process from a worker thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <future>
#include <system_error>
#include <thread>

#include <lwv/parallel.hpp>

namespace lwv::kernel::topology {

/// At most how many threads the passes use (16 unless set: `lwv bench topology --threads N`
/// measures the speed-up from 1 to 16). Process-wide: set it before a computation, not during one.
inline std::atomic<unsigned>& topologyThreadLimit() {
  static std::atomic<unsigned> limit{16};
  return limit;
}

inline unsigned topologyThreads() {
  return std::clamp(std::thread::hardware_concurrency(), 1u, std::clamp(topologyThreadLimit().load(), 1u, 16u));
}

// The fan-out itself is the SDK's (lwv/parallel.hpp), shared with the renderers.
using lwv::FirstError;
using lwv::forEachSlab;
using lwv::onThreads;

/// Starts f on a thread of its own, for a task that overlaps the caller's; where the system refuses
/// the thread, or where the passes are limited to one thread, f runs on the calling thread when
/// its result is asked for (same result, later).
template <typename F>
auto alongside(F&& f) {
  if (topologyThreads() == 1) return std::async(std::launch::deferred, std::forward<F>(f));
  try {
    return std::async(std::launch::async, f);
  } catch (const std::system_error&) {
    return std::async(std::launch::deferred, std::forward<F>(f));
  }
}

/// Runs f(begin, end) on chunks handed out one at a time (lwv::forEachChunk), in index order or
/// `backwards`, for passes whose result does not depend on the order of work: a pass whose cost
/// varies across the grid (a noisy region in one half of a scan) keeps every core busy to the end.
template <typename F>
void forEachChunkInOrder(std::uint64_t count, std::uint64_t chunk, unsigned threads, bool backwards, F&& f) {
  lwv::forEachChunk(count, chunk, threads, f, {backwards, nullptr});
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
