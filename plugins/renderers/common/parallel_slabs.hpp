// Splits [0, count) into one contiguous slab per hardware thread (at most 16) and runs
// f(begin, end) on each, the calling thread taking the first: for the renderers' per-voxel set-up
// passes, where every item is written once and only from reads of shared inputs.
#pragma once

#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

namespace lwv::rendering {

template <typename F>
void forEachSlab(std::int64_t count, F&& f) {
  const auto threads = static_cast<std::int64_t>(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
  const std::int64_t slabs = std::max<std::int64_t>(1, std::min(threads, count));
  std::vector<std::thread> pool;
  for (std::int64_t s = 1; s < slabs; ++s) pool.emplace_back([&f, s, slabs, count] { f(count * s / slabs, count * (s + 1) / slabs); });
  f(0, count / slabs);
  for (auto& t : pool) t.join();
}

}  // namespace lwv::rendering
