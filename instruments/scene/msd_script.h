// msd scripts (*.msd): patches for the original Pd/Max object, one message a line
// (docs/design.md "msd scripts"). `;` also separates messages and `#` starts a comment;
// `at TICK MESSAGE` schedules a message before step TICK. Each line goes through the one
// parser of engine/msd_message.h; MsdSchedule holds the scheduled ones resolved for a model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/msd_program.h"

namespace msd {

struct MsdLine {
  int line = 0;              // 1-based line in the file
  std::int64_t atTick = -1;  // -1: applied at load; else before step atTick
  MsdMessage message;
};

struct MsdScript {
  std::string file;
  int dims = 0;
  std::vector<MsdLine> atLoad;     // in file order
  std::vector<MsdLine> scheduled;  // sorted by tick, file order within a tick
};

// Parses and checks the script, then dry-runs every message on a scratch model in the
// order it will run, so an unknown name or a refused value is reported before anything
// is simulated. Throws ScriptError "FILE:LINE: FIELD: problem".
MsdScript LoadMsdScript(const std::string& path);
MsdScript ParseMsdScript(const std::string& text, const std::string& file);

// Runs the script's load-time messages on `model`. Throws ScriptError naming file and line.
template <typename S>
void ApplyAtLoad(Model<S>& model, const MsdScript& script);

// Builds the model with the script's load-time messages applied.
template <typename S>
Model<S> BuildModel(const MsdScript& script, IntegratorKind integrator = IntegratorKind::kMsd,
                    int substeps = 1);

// The scheduled messages, resolved for one model (and its copies) by a dry run at load; then
// RunBefore(tick) before each step runs them with no parsing, allocation or exception.
class MsdSchedule {
 public:
  MsdSchedule() = default;
  // Resolves the script's `at` messages against `model` as it will be when each runs (a dry
  // run on a copy), brings their new names into `model`, and reserves the room their
  // creations need plus `spareMasses` and `spareLinks` (for live edits). Throws ScriptError.
  template <typename S>
  MsdSchedule(const MsdScript& script, Model<S>& model, int spareMasses = 0, int spareLinks = 0);

  // Runs the ops due before step `tick` that have not run yet; kRestore results are passed to
  // `onReset` (the caller holds the state at load). No allocation.
  template <typename S, typename OnReset>
  void RunBefore(Model<S>& model, std::int64_t tick, MsdCounters& counters, MsdAnswerSink* answers,
                 OnReset&& onReset) noexcept {
    while (next_ < program_.ops.size() && program_.ops[next_].atTick <= tick) {
      const MsdResult r = ApplyMsdOp(model, program_.ops[next_++], program_, answers);
      if (r == MsdResult::kRestore) onReset();
      counters.Count(r);
    }
  }
  // The ops of ticks before `tick` (ops run before step t when t < tick): a copy of the
  // model catches up with the live one through it (names already adopted: not moved again).
  // Steps (bang) and answers (get) are left out: a copy follows the structure only.
  template <typename S, typename OnReset>
  void RunOnCopy(Model<S>& copy, std::size_t& cursor, std::int64_t tick, OnReset&& onReset) {
    while (cursor < program_.ops.size() && program_.ops[cursor].atTick < tick) {
      const MsdOp& op = program_.ops[cursor++];
      if (op.verb == MsdVerb::kBang || op.verb == MsdVerb::kGet) continue;
      if (ApplyMsdOp(copy, op, program_, nullptr) == MsdResult::kRestore) onReset();
    }
  }
  bool StructuralBetween(std::int64_t from, std::int64_t to) const;  // ticks [from, to)
  const MsdProgram& Program() const { return program_; }
  std::size_t Next() const { return next_; }
  void Rewind() { next_ = 0; }

 private:
  MsdProgram program_;
  std::size_t next_ = 0;
};

}  // namespace msd
