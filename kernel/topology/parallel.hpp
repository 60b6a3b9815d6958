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
#include <exception>
#include <future>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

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

/// The first exception that the parts of one parallel pass threw, handed to the caller after
/// the pass; the other parts run to their end (or stop early, where a pass asks `failed`).
class FirstError {
 public:
  template <typename F>
  void run(F&& f) noexcept {
    try {
      f();
    } catch (...) {
      capture(std::current_exception());
    }
  }
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  void capture(std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!first_) first_ = std::move(e);
    failed_.store(true, std::memory_order_relaxed);
  }
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
};

/// Runs work(t) for t = 0 … threads − 1, t = 0 on the calling thread, and returns once all are
/// done, rethrowing the first exception any of them threw. The parts are independent: where the
/// system refuses a thread (a process limit, std::system_error), the calling thread does the parts
/// that did not start, after its own; any other failure to start one is rethrown. So a part must
/// never wait for a fixed number of others (a barrier): it takes its work from a shared counter.
template <typename Work>
void onThreads(unsigned threads, FirstError& error, Work&& work) {
  std::vector<std::thread> pool;
  unsigned started = 1;
  bool failedToStart = false;
  try {
    for (; started < threads; ++started) pool.emplace_back([&error, &work, t = started] { error.run([&] { work(t); }); });
  } catch (const std::system_error&) {
  } catch (...) {
    error.capture(std::current_exception());
    failedToStart = true;
  }
  if (!failedToStart) {
    error.run([&] { work(0u); });
    for (unsigned t = started; t < threads; ++t) error.run([&] { work(t); });
  }
  for (auto& thread : pool) thread.join();
  error.rethrow();
}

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

/// Runs f(slab, begin, end) on `slabs` contiguous parts of [0, count), the calling thread
/// taking slab 0; returns when all are done (rethrowing the first exception of any).
template <typename F>
void forEachSlab(std::uint64_t count, unsigned slabs, F&& f) {
  slabs = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(slabs, count)));
  FirstError error;
  onThreads(slabs, error, [&](unsigned s) { f(s, count * s / slabs, count * (s + 1) / slabs); });
}

/// Runs f(begin, end) on the chunks [i·chunk, (i + 1)·chunk) ∩ [0, count), handed out one at a
/// time to `threads` threads (the calling thread among them), in index order or `backwards`
/// (the last chunk first), for passes whose result does not depend on the order of work: a pass
/// whose cost varies across the grid (a noisy region in one half of a scan) keeps every core busy
/// to the end. Returns when all are done; after an exception no further chunk is handed out, and
/// the first exception is rethrown.
template <typename F>
void forEachChunkInOrder(std::uint64_t count, std::uint64_t chunk, unsigned threads, bool backwards, F&& f) {
  chunk = std::max<std::uint64_t>(chunk, 1);
  const std::uint64_t chunks = (count + chunk - 1) / chunk;
  std::atomic<std::uint64_t> next{0};
  FirstError error;
  const auto work = [&](unsigned) {
    for (std::uint64_t i; !error.failed() && (i = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      const std::uint64_t c = backwards ? chunks - 1 - i : i;
      f(c * chunk, std::min(count, (c + 1) * chunk));
    }
  };
  threads = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(threads, chunks)));
  onThreads(threads, error, work);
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
