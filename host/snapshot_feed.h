// The scene's state for display (docs/design.md: state goes out through a triple buffer): the
// audio thread fills one of three preallocated SceneSnapshots after a tick and publishes it;
// the window takes the newest. Neither side blocks; the snapshots' capacity is fixed here,
// at construction, so publishing never allocates.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "host/triple_buffer.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::host {

class SnapshotFeed {
 public:
  // Control thread: room for this many masses, links and axes in each of the three slots.
  SnapshotFeed(int masses, int links, int dims) {
    buffer_.ForEachSlot([&](SceneSnapshot& s) { s.Reserve(masses, links, dims); });
  }
  SnapshotFeed(const SnapshotFeed&) = delete;
  SnapshotFeed& operator=(const SnapshotFeed&) = delete;

  // Control thread: only this player publishes (during a preset crossfade the old one is
  // quiet). Call before handing the player to the audio thread.
  void SetActive(const ScenePlayer* player) { active_.store(player, std::memory_order_release); }

  // Audio thread only. Wait-free and allocation-free: fills the back slot in place and
  // publishes it. At most `maxHz` snapshots a second of model time are published.
  void OnTick(const ScenePlayer& player) {
    if (&player != active_.load(std::memory_order_acquire)) return;
    if (player.Ticks() % EveryTicks(player.TickRate()) != 0) return;
    player.Snapshot(buffer_.Back());
    buffer_.Publish();
    published_.fetch_add(1, std::memory_order_relaxed);
  }
  // The ticks between two snapshots at `tickRate` Hz: at most kMaxHz a second.
  static std::int64_t EveryTicks(double tickRate) {
    return static_cast<std::int64_t>(tickRate > kMaxHz ? tickRate / kMaxHz : 1);
  }
  // A tick observer (ScenePlayer::SetTickObserver) that calls OnTick; real-time safe.
  std::function<void(const ScenePlayer&)> Observer() {
    return [this](const ScenePlayer& p) { OnTick(p); };
  }

  // Reader thread only (the window). Wait-free: the newest published snapshot, else the one
  // returned last (serial 0 before the first publication).
  const SceneSnapshot& Read() { return buffer_.Read(); }
  // Any thread.
  std::uint64_t Published() const { return published_.load(std::memory_order_relaxed); }

 private:
  static constexpr double kMaxHz = 120;
  TripleBuffer<SceneSnapshot> buffer_;  // the one triple buffer (triple_buffer.h)
  std::atomic<const ScenePlayer*> active_{nullptr};
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace msd::host
