// The one fan-out (lwv/parallel.hpp) and the renderers' use of it: every item once, a worker's
// exception at the caller, a cancel that stops the handing out.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include <lwv/parallel.hpp>

#include "../../../plugins/renderers/common/parallel_slabs.hpp"

TEST(Parallel, EveryChunkRunsOnceInEitherOrder) {
  for (const bool backwards : {false, true}) {
    std::vector<std::atomic<int>> seen(1001);
    const bool done = lwv::forEachChunk(seen.size(), 64, 4, [&](std::uint64_t begin, std::uint64_t end) {
      for (auto i = begin; i < end; ++i) ++seen[i];
    }, {backwards, nullptr});
    EXPECT_TRUE(done);
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << i << (backwards ? " backwards" : "");
  }
}

// On one thread the handing out is in order, so what stops is exact; on two, the other thread may
// finish its trivial chunks before the throw or the cancel lands, so only the outcome is checked.
TEST(Parallel, OneThreadTakesTheChunksInTheOrderAsked) {
  for (const bool backwards : {false, true}) {
    std::vector<std::uint64_t> begins;
    lwv::forEachChunk(10, 3, 1, [&](std::uint64_t begin, std::uint64_t) { begins.push_back(begin); }, {backwards, nullptr});
    EXPECT_EQ(begins, backwards ? (std::vector<std::uint64_t>{9, 6, 3, 0}) : (std::vector<std::uint64_t>{0, 3, 6, 9}));
  }
}

TEST(Parallel, AChunksExceptionReachesTheCallerAndStopsTheHandingOut) {
  int ran = 0;
  EXPECT_THROW(lwv::forEachChunk(1000, 1, 1,
                                 [&](std::uint64_t begin, std::uint64_t) {
                                   ++ran;
                                   if (begin == 3) throw std::runtime_error("chunk 3");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ran, 4);
  EXPECT_THROW(lwv::forEachChunk(1000, 1, 2,
                                 [&](std::uint64_t begin, std::uint64_t) {
                                   if (begin == 3) throw std::runtime_error("chunk 3");
                                 }),
               std::runtime_error);
}

TEST(Parallel, ACancelStopsTheHandingOutAndSaysSo) {
  std::atomic<bool> cancel{false};
  int ran = 0;
  const bool done = lwv::forEachChunk(1000, 1, 1, [&](std::uint64_t begin, std::uint64_t) {
    ++ran;
    if (begin == 10) cancel = true;
  }, {false, &cancel});
  EXPECT_FALSE(done);
  EXPECT_EQ(ran, 11);
  std::atomic<int> none{0};
  EXPECT_FALSE(lwv::forEachChunk(1000, 1, 2, [&](std::uint64_t, std::uint64_t) { ++none; }, {false, &cancel}));
  EXPECT_EQ(none.load(), 0);
}

TEST(Parallel, SlabsCoverTheRangeInOrderAndForwardTheirException) {
  std::vector<int> owner(10, -1);
  lwv::forEachSlab(owner.size(), 3, [&](unsigned slab, std::uint64_t begin, std::uint64_t end) {
    for (auto i = begin; i < end; ++i) owner[i] = static_cast<int>(slab);
  });
  EXPECT_EQ(owner, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 2, 2}));
  EXPECT_THROW(lwv::forEachSlab(10, 3, [](unsigned slab, std::uint64_t, std::uint64_t) {
    if (slab == 2) throw std::runtime_error("slab 2");
  }), std::runtime_error);
}

// Before the SDK's fan-out, a renderer worker that threw ended the process (std::terminate).
TEST(Parallel, ARendererWorkersExceptionReachesTheCaller) {
  std::atomic<int> next{0};
  EXPECT_THROW(lwv::rendering::onWorkers(2,
                                         [&] {
                                           while (next.fetch_add(1) < 8) {
                                           }
                                           throw std::runtime_error("a tile failed");
                                         }),
               std::runtime_error);
  std::atomic<int> sum{0};
  lwv::rendering::forEachSlab(5, [&](std::int64_t begin, std::int64_t end) { sum += static_cast<int>(end - begin); });
  EXPECT_EQ(sum, 5);
}
