// The messages between the plugin's audio side and its worker (lv2/instrument.h). Plain
// data: the host copies them through its own queues.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lv2/instrument.h"

namespace msd::lv2 {

enum : std::uint32_t {
  kJobLoad = 1,     // text: a scene path (patch:Set #scene)
  kJobEdit = 2,     // text: one msd edit message (patch:Set #edit)
  kJobRestore = 3,  // the record Restore left in pendingRestore_
  kJobFree = 4,     // retired: a scene the audio thread is done with
};

struct Instrument::Job {
  std::uint32_t kind = 0;
  std::uint32_t size = 0;  // bytes of text
  LoadedScene* retired = nullptr;
  char text[kMaxText];
};

// Only the used part of a job travels.
inline std::uint32_t JobBytes(const Instrument::Job& job) {
  return static_cast<std::uint32_t>(offsetof(Instrument::Job, text) + job.size);
}

enum : std::uint32_t {
  kReplySwap = 1,  // loaded: the scene to play from the next block
  kReplyEdit = 2,  // edit: prepared on the newest scene's player, to install
};

struct Instrument::Reply {
  std::uint32_t kind = 0;
  LoadedScene* loaded = nullptr;
  SceneEdit* edit = nullptr;
};

}  // namespace msd::lv2
