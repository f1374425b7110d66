#include "host/triple_buffer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace msd::host {
namespace {

struct Snapshot {
  std::uint64_t a = 0, b = 0, c = 0;
};

TEST(TripleBuffer, ReaderGetsTheNewestValueAndKeepsItUntilTheNextWrite) {
  TripleBuffer<Snapshot> tb;
  EXPECT_EQ(tb.Read().a, 0u);
  tb.Write({1, 1, 1});
  tb.Write({2, 2, 2});
  EXPECT_EQ(tb.Read().a, 2u);
  EXPECT_EQ(tb.Read().a, 2u);
  tb.Write({3, 3, 3});
  EXPECT_EQ(tb.Read().a, 3u);
}

TEST(TripleBuffer, ConcurrentReadsNeverSeeATornOrOlderSnapshot) {
  TripleBuffer<Snapshot> tb;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= 1'000'000; ++i) tb.Write({i, i * 3, i * 7});
    done = true;
  });
  std::uint64_t last = 0;
  while (!done) {
    const Snapshot s = tb.Read();
    ASSERT_EQ(s.b, s.a * 3);
    ASSERT_EQ(s.c, s.a * 7);
    ASSERT_GE(s.a, last);
    last = s.a;
  }
  writer.join();
  EXPECT_EQ(tb.Read().a, 1'000'000u);
}

}  // namespace
}  // namespace msd::host
