// An msd message for a running scene, prepared off the audio thread. The control thread
// resolves it against its own copy of the model (engine/msd_program.h: names become name
// ids, creation numbers stay), applies it there and compiles that copy's tick plan; the audio
// thread then runs the same ops on the live model and swaps the plan in, so it neither
// parses, allocates nor rebuilds. The control thread owns the packet; the audio thread
// stamps the tick it ran at, and the control thread then frees it.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/model.h"
#include "engine/msd_program.h"

namespace msd {

struct SceneEdit {
  const void* owner = nullptr;  // the ScenePlayer it was prepared for
  MsdProgram program;
  TickPlan plan;         // compiled for the structure after `program`, when it changed it
  bool hasPlan = false;  // false: `program` left the structure as it was (no plan compiled)
  std::vector<int> ids;  // [scene] polyphony: the creation numbers the op names, for the copies
  std::int64_t preparedAt = 0;              // the copy's tick: it had run the schedule up to there
  std::atomic<std::int64_t> appliedAt{-1};  // set by the audio thread (release): ticks done
  bool installed = false;                   // the plan matched and was swapped in
};

}  // namespace msd
