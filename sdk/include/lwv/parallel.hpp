// lwv SDK — the one way lwv fans work out over threads, header-only, for the kernel and for
// plugins alike (a renderer's tiles, a pass over every voxel).
//
// What every fan-out needs and hand-written ones kept forgetting:
//   - what a part throws reaches the caller once all threads are joined (the first exception),
//     instead of ending the process from a worker thread;
//   - a thread the system refuses to start (its limit on threads, little memory) leaves its part
//     to the calling thread, instead of std::terminate through a vector of joinable threads;
//   - a pass handed out in chunks stops handing them out when asked to (a cancel flag) or once a
//     part has thrown.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

namespace lwv {

/// The machine's cores (at least 1).
inline unsigned coreCount() { return std::max(1u, std::thread::hardware_concurrency()); }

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
/// system refuses a thread (std::system_error, or std::bad_alloc for its state), the calling
/// thread does the parts that did not start, after its own; any other failure to start one is
/// rethrown. So a part must never wait
/// for a fixed number of others (a barrier): it takes its work from a shared counter.
template <typename Work>
void onThreads(unsigned threads, FirstError& error, Work&& work) {
  std::vector<std::thread> pool;
  unsigned started = 1;
  bool failedToStart = false;
  try {
    pool.reserve(threads);
    for (; started < threads; ++started) pool.emplace_back([&error, &work, t = started] { error.run([&] { work(t); }); });
  } catch (const std::system_error&) {  // the system's limit on threads
  } catch (const std::bad_alloc&) {     // little memory for a thread's state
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

/// Runs f(slab, begin, end) on `slabs` contiguous parts of [0, count) (at most one per item), the
/// calling thread taking slab 0; returns when all are done, rethrowing the first exception.
template <typename F>
void forEachSlab(std::uint64_t count, unsigned slabs, F&& f) {
  slabs = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(slabs, count)));
  FirstError error;
  onThreads(slabs, error, [&](unsigned s) { f(s, count * s / slabs, count * (s + 1) / slabs); });
}

/// How a chunked pass is handed out.
struct ChunkOrder {
  bool backwards = false;                   ///< the last chunk first
  const std::atomic<bool>* cancel = nullptr;  ///< once set, no further chunk is handed out
};

/// Runs f(begin, end) on the chunks [i·chunk, (i + 1)·chunk) ∩ [0, count), handed out one at a
/// time to `threads` threads (the calling thread among them): a pass whose cost varies across its
/// items keeps every thread busy to the end. After an exception or a cancel no further chunk is
/// handed out (those in flight finish); the first exception is rethrown. Returns whether every
/// chunk ran (false: cancelled).
template <typename F>
bool forEachChunk(std::uint64_t count, std::uint64_t chunk, unsigned threads, F&& f, ChunkOrder order = {}) {
  chunk = std::max<std::uint64_t>(chunk, 1);
  const std::uint64_t chunks = (count + chunk - 1) / chunk;
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> stopped{false};
  FirstError error;
  const auto cancelled = [&] { return order.cancel && order.cancel->load(std::memory_order_relaxed); };
  const auto work = [&](unsigned) {
    for (std::uint64_t i; !error.failed() && (i = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      if (cancelled()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const std::uint64_t c = order.backwards ? chunks - 1 - i : i;
      f(c * chunk, std::min(count, (c + 1) * chunk));
    }
  };
  threads = static_cast<unsigned>(std::max<std::uint64_t>(1, std::min<std::uint64_t>(threads, chunks)));
  onThreads(threads, error, work);
  return !stopped.load(std::memory_order_relaxed);
}

}  // namespace lwv
