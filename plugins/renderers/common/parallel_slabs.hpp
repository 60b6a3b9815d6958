// The renderers' threads. A request for more threads than the machine has cores is clamped to the
// cores (more never helps: the work is compute bound), and a thread the system refuses to start
// (its limit on threads, or little memory) leaves its share to the threads that run, instead of
// std::terminate through a vector of joinable threads.
#pragma once

#include <algorithm>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

namespace lwv::rendering {

/// The machine's cores (at least 1).
inline unsigned coreCount() { return std::max(1u, std::thread::hardware_concurrency()); }

/// Threads for a request: 0 means one per core; more than the cores is clamped to them.
inline unsigned workerCount(unsigned requested) { return requested == 0 ? coreCount() : std::min(requested, coreCount()); }

/// Runs work() on `workers` threads, the calling thread one of them, and joins them. work() must
/// take its items from a shared counter, so that it finishes whatever number of threads started.
template <typename F>
void onWorkers(unsigned workers, F&& work) {
  std::vector<std::thread> pool;
  try {
    for (unsigned t = 1; t < workers; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads than asked for: the ones that started (and this one) share the work.
  }
  work();
  for (auto& t : pool) t.join();
}

/// Splits [0, count) into one contiguous slab per core (at most 16) and runs f(begin, end) on
/// each, the calling thread taking the first and any slab whose thread could not be started: for
/// the renderers' per-voxel set-up passes, where every item is written once and only from reads of
/// shared inputs.
template <typename F>
void forEachSlab(std::int64_t count, F&& f) {
  const auto threads = static_cast<std::int64_t>(std::min(coreCount(), 16u));
  const std::int64_t slabs = std::max<std::int64_t>(1, std::min(threads, count));
  std::vector<std::thread> pool;
  std::int64_t started = 1;
  try {
    for (; started < slabs; ++started)
      pool.emplace_back([&f, s = started, slabs, count] { f(count * s / slabs, count * (s + 1) / slabs); });
  } catch (const std::system_error&) {
  }
  f(0, count / slabs);
  for (std::int64_t s = started; s < slabs; ++s) f(count * s / slabs, count * (s + 1) / slabs);
  for (auto& t : pool) t.join();
}

}  // namespace lwv::rendering
