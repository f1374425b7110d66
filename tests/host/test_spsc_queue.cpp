#include "host/spsc_queue.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace msd::host {
namespace {

TEST(SpscQueue, RoundsCapacityUpAndCountsDropsWhenFull) {
  SpscQueue<int> q(5);
  EXPECT_EQ(q.Capacity(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(q.TryPush(i));
  EXPECT_FALSE(q.TryPush(99));
  EXPECT_FALSE(q.TryPush(99));
  EXPECT_EQ(q.Drops(), 2u);
  int v = -1;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(q.TryPop(v));
    EXPECT_EQ(v, i);  // FIFO, and the refused items are not in it
  }
  EXPECT_FALSE(q.TryPop(v));
}

TEST(SpscQueue, BulkPushIsAllOrNothingAcrossTheWrap) {
  SpscQueue<float> q(8);
  std::vector<float> in = {1, 2, 3, 4, 5, 6};
  ASSERT_TRUE(q.TryPushAll(in));
  std::vector<float> out(4);
  ASSERT_EQ(q.PopSome(out), 4u);  // head at 4, 2 left
  ASSERT_TRUE(q.TryPushAll(in));  // wraps: 8 in the ring
  EXPECT_FALSE(q.TryPushAll(std::vector<float>{7}));
  EXPECT_EQ(q.Drops(), 1u);
  std::vector<float> all(16);
  ASSERT_EQ(q.PopSome(all), 8u);
  const std::vector<float> want = {5, 6, 1, 2, 3, 4, 5, 6};
  EXPECT_EQ(std::vector<float>(all.begin(), all.begin() + 8), want);
}

TEST(SpscQueue, TwoThreadsSeeEveryItemInOrder) {
  struct Item {
    std::uint64_t seq, check;
  };
  SpscQueue<Item> q(64);
  constexpr std::uint64_t kN = 2'000'000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN;)
      if (q.TryPush({i, i * 2654435761u})) ++i;
  });
  std::uint64_t next = 0;
  Item it{};
  while (next < kN) {
    if (!q.TryPop(it)) continue;
    ASSERT_EQ(it.seq, next);
    ASSERT_EQ(it.check, next * 2654435761u);  // the payload was published with the index
    ++next;
  }
  producer.join();
}

}  // namespace
}  // namespace msd::host
