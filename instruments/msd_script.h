// msd scripts (*.msd): patches for the original Pd/Max object, one message a line
// (DESIGN.md "msd scripts"). `;` also separates messages and `#` starts a comment.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model.h"

namespace msd {

// A refused file: what() is one line "FILE:LINE: FIELD: problem".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MsdMessage {
  int line = 0;                    // 1-based line in the file
  std::int64_t atTick = -1;        // -1: applied at load; else before step atTick
  std::vector<std::string> words;  // verb, then arguments
};

struct MsdScript {
  std::string file;
  int dims = 0;
  std::vector<MsdMessage> atLoad;     // in file order
  std::vector<MsdMessage> scheduled;  // sorted by tick, file order within a tick
};

// Parses and checks the script, then dry-runs every message on a scratch model in the
// order it will run, so an unknown name or a refused value is reported before anything
// is simulated. Throws ScriptError.
MsdScript LoadMsdScript(const std::string& path);
MsdScript ParseMsdScript(const std::string& text, const std::string& file);

// Applies one message to the model. Throws ScriptError naming file and line.
template <typename S>
void ApplyMsdMessage(Model<S>& model, const MsdMessage& message, const std::string& file);
// The same, resolving names into `scratch`: a message that creates nothing allocates nothing
// once scratch holds as many indices as the model has masses and links (MsdSchedule).
template <typename S>
void ApplyMsdMessage(Model<S>& model, const MsdMessage& message, const std::string& file,
                     std::vector<int>& scratch);
// Creation messages (mass, link, tLink, nLink) allocate whatever the scratch.
bool MsdMessageAllocates(const MsdMessage& message);

// Builds the model with the script's load-time messages applied.
template <typename S>
Model<S> BuildModel(const MsdScript& script, IntegratorKind integrator = IntegratorKind::kMsd,
                    int substeps = 1);

// Plays the scheduled messages: call Before(tick) before each step.
class MsdSchedule {
 public:
  // `elements`: room for that many masses or links named by one message (allocates here).
  explicit MsdSchedule(const MsdScript& script, std::size_t elements = 0) : script_(&script) {
    scratch_.reserve(elements);
  }
  // No allocation for messages that create nothing, within the room reserved.
  template <typename S>
  void Before(Model<S>& model, std::int64_t tick) {
    const auto& list = script_->scheduled;
    while (next_ < list.size() && list[next_].atTick <= tick)
      ApplyMsdMessage(model, list[next_++], script_->file, scratch_);
  }

 private:
  const MsdScript* script_;
  size_t next_ = 0;
  std::vector<int> scratch_;
};

}  // namespace msd
