// The renderers' threads, over the SDK's fan-out (lwv/parallel.hpp): what a worker throws reaches
// the caller once all are joined (before, it ended the process), and a thread the system refuses
// to start leaves its share to the threads that run. A request for more threads than the machine
// has cores is clamped to the cores (more never helps: the work is compute bound).
#pragma once

#include <algorithm>
#include <cstdint>

#include <lwv/parallel.hpp>

namespace lwv::rendering {

/// Threads for a request: 0 means one per core; more than the cores is clamped to them.
inline unsigned workerCount(unsigned requested) { return requested == 0 ? lwv::coreCount() : std::min(requested, lwv::coreCount()); }

/// Runs work() on `workers` threads, the calling thread one of them, and joins them, rethrowing
/// the first exception a worker threw. work() must take its items from a shared counter, so that
/// it finishes whatever number of threads started (a refused thread's call runs on the caller,
/// after its own, and finds the counter done).
template <typename F>
void onWorkers(unsigned workers, F&& work) {
  lwv::FirstError error;
  lwv::onThreads(std::max(workers, 1u), error, [&](unsigned) { work(); });
}

/// Splits [0, count) into one contiguous slab per core (at most 16) and runs f(begin, end) on
/// each, the calling thread taking the first: for the renderers' per-voxel set-up passes, where
/// every item is written once and only from reads of shared inputs.
template <typename F>
void forEachSlab(std::int64_t count, F&& f) {
  if (count <= 0) return f(0, 0);
  lwv::forEachSlab(static_cast<std::uint64_t>(count), std::min(lwv::coreCount(), 16u), [&](unsigned, std::uint64_t begin, std::uint64_t end) {
    f(static_cast<std::int64_t>(begin), static_cast<std::int64_t>(end));
  });
}

}  // namespace lwv::rendering
