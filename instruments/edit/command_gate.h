// One gate for every door (issue 25): the terminal, OSC, the window's editor and the LV2
// worker send their scene commands and msd messages through it. It holds the tick budget's
// checks (instruments/play/tick_budget.h) and the edit transaction: prepare the message on the
// player's copy (ScenePlayer::PrepareMessage), post it to the audio thread, and take it back
// from the copy (CancelEdit) when it is refused or the queue is full. Each door is a small
// object that turns its input into calls here. Control thread only, one thread at a time.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "engine/msd_message.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/tick_budget.h"

namespace msd {

class CommandGate {
 public:
  // Hands a command to the audio thread, at once (atSample < 0) or stamped for that sample
  // (ScenePlayer::ApplyAt); false when its queue is full. Must not throw.
  using Post = std::function<bool(const SceneCommand& command, std::int64_t atSample)>;
  static constexpr const char* kQueueFull = "command queue full";

  // `budget`: none checks nothing (the LV2 plugin's host sets its own clock).
  CommandGate(ScenePlayer& player, Post post, std::optional<TickBudget> budget = std::nullopt);

  // The player edits are prepared on (a preset switch hands the gate the new one).
  void SetPlayer(ScenePlayer& player, std::optional<TickBudget> budget);
  ScenePlayer& Player() const { return *player_; }

  // A scene command: "" when posted; else why not (a clock setting over the budget: its
  // line; or kQueueFull).
  std::string Scene(const SceneCommand& command, std::int64_t atSample = -1);
  // An msd message, as text (a script line, the terminal's `edit`, the LV2 patch) or parsed
  // (OSC, the editor): prepared, checked against the budget (`checkSize`: a model grown past
  // what the clock affords is refused), posted, or taken back. "" or why not. Throws
  // ScriptError "edit: FIELD: problem" for a bad message, or when too many edits wait.
  std::string Edit(const std::string& text, std::int64_t atSample = -1, bool checkSize = true);
  std::string Message(const MsdMessage& message, std::int64_t atSample = -1, bool checkSize = true);

 private:
  std::string PostEdit(SceneEdit* edit, std::int64_t atSample, bool checkSize);

  ScenePlayer* player_;
  Post post_;
  std::optional<TickBudget> budget_;
};

}  // namespace msd
