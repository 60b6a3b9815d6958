// The topology passes over the grid split it into one contiguous slab per core (both cores of
// the machines this is tuned on; at most 16). Passes whose results do not depend on the order
// of work share their arrays through relaxed atomic_ref (plain loads and stores on x86).
#pragma once

#include <algorithm>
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

}  // namespace lwv::kernel::topology
