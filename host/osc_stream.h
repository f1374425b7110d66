// The model's state on its way out over OSC (docs/osc.md): the audio thread copies the values
// of `get` selectors into a preallocated ring of frames, every K ticks (the stream) and after
// a block for each query the control thread posted; the sender thread (osc_sender.h) formats
// and sends them. The audio side never allocates, locks or waits: a full ring drops the frame
// and counts it, a frame too small for the model truncates it and counts that.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/msd_message.h"
#include "engine/msd_program.h"
#include "host/audio_engine.h"
#include "host/osc_clock.h"
#include "host/spsc_queue.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd::host {

// Where an answer goes: host and port as text; an empty host means --osc-out.
struct OscReply {
  char host[64] = {};
  char port[8] = {};
};

// What the stream holds, or what a query asks: one op of msd's that answers (get in one of its
// forms, a flat list, infosL), answered at /msd/<msd's outlet name> (MsdAnswerName).
struct OscSelection {
  MsdVerb verb = MsdVerb::kGet;  // kGet, kList (massesPosL...) or kInfos (infosL)
  MsdSelector selector = MsdSelector::kMassesPos;
  MsdGetForm form = MsdGetForm::kEach;  // SEL NO, SELName ID, SELMean, SELStd, SELNo, SELId
  std::int8_t axis = -1;                // kList: massesPosXL..ZL (0..2), -1 every axis
  MsdTarget target;         // every element, an id or a name (ScenePlayer::ResolveAnswers)
  bool descriptor = false;  // a §5.2 descriptor instead of a selector
  SourceKind source = SourceKind::kMeanPosition;  // which one
  std::int16_t entry = -1;  // the stream entry ([[osc]]) it comes from: its address
};

// At most this many ops in one /msd/get (msd's `get SEL e1 ... e16`), answered in one bundle.
inline constexpr int kMaxOscQueryParts = 16;

struct OscQuery {
  std::array<OscSelection, kMaxOscQueryParts> what;
  int count = 0;
  OscReply reply;
};

// One answer: a mass (or link) and its `count` values at values[offset..].
struct OscItem {
  OscSelection what;
  std::int32_t id = -1;
  char name[32] = {};  // truncated to 31 bytes
  std::uint16_t count = 0;
  std::uint32_t offset = 0;
};

struct OscFrame {
  std::int64_t tick = 0;    // the state after this many ticks
  std::int64_t sample = 0;  // the player's SampleClock() then (the bundle's time tag)
  bool isQuery = false;
  bool truncated = false;  // the model did not fit in the frame
  OscReply reply;          // queries
  std::uint32_t itemCount = 0;
  const OscItem* items = nullptr;  // into the ring's storage
  const float* values = nullptr;
};

struct OscStreamCounters {
  std::uint64_t framesWritten = 0;
  std::uint64_t framesDropped = 0;    // the ring was full (a slow sender)
  std::uint64_t framesTruncated = 0;  // more elements than a frame holds
  std::uint64_t queriesDropped = 0;   // the query queue was full
};

class OscStream : public BlockHook {
 public:
  // Control thread: `frames` slots of `items` answers and `values` floats each; the stream
  // sends `entries` every `every` ticks (0: no stream). `addresses[e]` (when not empty)
  // replaces the address of what entry e sends.
  OscStream(int frames, int items, int values, std::vector<OscSelection> entries, int every,
            std::vector<std::string> addresses = {});
  // Any thread: the address of stream entry `entry`, or empty.
  const std::string& Address(int entry) const;

  // Control thread: the player whose ticks stream (the others, fading out, are quiet).
  void SetActive(const ScenePlayer* player) { active_.store(player, std::memory_order_release); }
  // Control thread only (one producer). False when the query queue is full (counted).
  bool PostQuery(const OscQuery& query);

  // Audio thread: a tick observer (ScenePlayer::SetTickObserver) for the stream.
  void OnTick(const ScenePlayer& player) noexcept;
  // Audio thread, after each block: answers the queries waiting.
  void AfterBlock(const ScenePlayer& player) noexcept override;
  // Audio thread, before each block's samples: anchors the clock (osc_clock.h).
  void BeforeBlock(const ScenePlayer& player, std::int64_t nowNs, int frames) noexcept override;
  // Time tags both ways (any thread; the audio thread anchors it).
  const OscClock& Clock() const { return clock_; }

  // Sender thread only: the oldest frame, or null; Pop() frees it.
  const OscFrame* Front();
  void Pop();

  // Any thread.
  OscStreamCounters Counters() const;
  int Every() const { return every_; }

 private:
  void Write(const ScenePlayer& player, std::span<const OscSelection> what, bool isQuery,
             const OscReply* reply) noexcept;

  int itemsPerFrame_, valuesPerFrame_;
  std::vector<OscSelection> entries_;
  int every_;
  std::vector<std::string> addresses_;
  std::vector<OscFrame> frames_;
  std::vector<OscItem> items_;
  std::vector<float> values_;
  SpscQueue<OscQuery> queries_{64};
  std::atomic<std::size_t> head_{0}, tail_{0};
  std::atomic<const ScenePlayer*> active_{nullptr};
  OscClock clock_;
  std::atomic<std::uint64_t> written_{0}, dropped_{0}, truncated_{0}, queriesDropped_{0};
};

}  // namespace msd::host
