// The window's feed (host/snapshot_feed.h) on the one triple buffer: snapshots filled in place
// by the thread that runs the scene, the newest one read by another, never torn or older.
#include "host/snapshot_feed.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "instruments/play/scene_player.h"

namespace msd::host {
namespace {

TEST(SnapshotFeed, PublishesTheActivePlayersNewestStateOnly) {
  ScenePlayer player(LoadScene("additive"), 48000, 256);
  ScenePlayer other(LoadScene("additive"), 48000, 256);
  SnapshotFeed feed(64, 64, 3);
  EXPECT_EQ(feed.Read().serial, 0u);  // nothing published yet
  feed.SetActive(&player);
  player.SetTickObserver(feed.Observer());
  other.SetTickObserver(feed.Observer());
  std::vector<float> out(256);
  for (int i = 0; i < 10; ++i) player.Process({}, out, 256);
  for (int i = 0; i < 10; ++i) other.Process({}, out, 256);  // not active: publishes nothing
  const SceneSnapshot& s = feed.Read();
  EXPECT_GT(s.serial, 0u);
  EXPECT_EQ(feed.Published(), player.Counters().ticks);  // 100 Hz: every tick published
  EXPECT_EQ(s.tick, static_cast<std::int64_t>(player.Counters().ticks));
  EXPECT_EQ(s.massCount, 30);
  EXPECT_EQ(s.position[25 * 2], static_cast<float>(player.MassValue(25, 0, 0)));
}

TEST(SnapshotFeed, AReaderOnAnotherThreadSeesTicksOnlyGoForward) {
  ScenePlayer player(LoadScene("additive"), 48000, 64);
  SnapshotFeed feed(64, 64, 3);
  feed.SetActive(&player);
  player.SetTickObserver(feed.Observer());
  std::atomic<bool> done{false};
  std::thread reader([&] {
    std::int64_t last = -1;
    while (!done.load()) {
      const SceneSnapshot& s = feed.Read();
      if (s.serial == 0) continue;
      EXPECT_GE(s.tick, last);
      EXPECT_EQ(s.massCount, 30);
      last = s.tick;
    }
  });
  std::vector<float> out(64);
  for (int i = 0; i < 4000; ++i) player.Process({}, out, 64);
  done.store(true);
  reader.join();
  EXPECT_EQ(feed.Published(), player.Counters().ticks);
}

}  // namespace
}  // namespace msd::host
