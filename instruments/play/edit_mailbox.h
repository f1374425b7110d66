// msd messages for a running scene (instruments/play/scene_edit.h), both ends. The control thread
// prepares each message on its copy of the model; the audio thread runs it on the live model
// and stamps it; the control thread then frees it.
//
// The copy follows every structural change of the live model in the live order: the
// schedule's ops up to the tick the audio thread published, and each edit at the tick the
// audio thread stamped on it. An edit that the copy ran before a scheduled structural op which
// the live model ran first (it was posted just before that tick and arrived after it) makes
// the copy rebuild from its base, in the live order (Resync).
//
// Bounded (issue 25, finding 4): the base is the state at load until kRebaseAfter edits are
// logged; then, at a moment when no edit is in flight, the copy (which the live model then
// matches, element for element) becomes the new base and the log is cleared. The log, and
// what a resync replays, never exceed kRebaseAfter edits, however long the session. An edit
// that leaves the structure as it was (setK, forceX...) compiles no plan.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/msd_message.h"
#include "instruments/play/physics.h"
#include "instruments/play/scene_edit.h"

namespace msd {

class EditMailbox {
 public:
  // Edits prepared and not yet stamped: room for a flood of OSC messages between two blocks
  // (10,000 a second is 53 a 256-frame block), under the command queue's 256.
  static constexpr int kMaxInFlight = 192;
  // Logged edits after which the copy becomes the base (a clone of the model: the cost of
  // one resync, spread over this many edits).
  static constexpr std::size_t kRebaseAfter = 64;

  // Off the audio thread, before the audio thread runs `live`: what makes the copy of `live`
  // (its state at load, made at the first edit or get, then brought to the live tick).
  explicit EditMailbox(const Physics& live);
  ~EditMailbox();  // frees every packet still held (the audio thread is done with them)
  EditMailbox(const EditMailbox&) = delete;
  EditMailbox& operator=(const EditMailbox&) = delete;

  // ---- Control thread ----
  // Resolves `message` on the copy (ScriptError "edit: FIELD: problem"; the copy does not
  // change), applies it there and compiles the tick plan for the live model's room.
  SceneEdit* Prepare(const MsdMessage& message, const void* owner);
  void Cancel(SceneEdit* edit);  // a post that failed: the copy forgets it
  // A message that answers (get, msd's flat lists, infosL) resolved on the copy, for the audio
  // thread to answer (names as the live model holds them): one op, or one an element of
  // `get SEL e1 e2 ...`. ScriptError "get: FIELD: problem" for a name the model does not hold.
  std::vector<MsdOp> ResolveAnswers(const MsdMessage& message);
  int Collect();  // frees the packets the audio thread stamped; how many
  // The creation numbers `ref` names on the copy now (Physics::ResolveIds).
  void ResolveIds(const MsdRef& ref, bool links, std::vector<int>& ids) const {
    Copy().ResolveIds(ref, links, ids);
  }
  std::uint64_t Resyncs() const { return resyncs_; }
  std::uint64_t Rebases() const { return rebases_; }
  // Edits a resync would replay now (the log since the base, and those in flight).
  std::size_t ReplayLength() const { return log_.size() + inFlight_.size(); }
  // Masses + links of the copy: the model as the edits prepared so far leave it.
  std::size_t CopyElements() const { return Copy().Elements(); }

  // ---- Audio thread ----
  // Runs a packet on the live model and stamps it (its owner frees it); a packet prepared for
  // another player is stamped as not run. No allocation.
  void Receive(SceneEdit* edit, const void* owner, Physics& live, std::int64_t ticks) noexcept;
  void PublishTicks(std::int64_t ticks) { publishedTicks_.store(ticks, std::memory_order_release); }
  // Edits that needed no rebuild on the audio thread: their plan swapped in, or none needed;
  // WithoutPlan() counts the latter.
  std::uint64_t Installed() const { return installed_; }
  std::uint64_t WithoutPlan() const { return withoutPlan_; }
  std::uint64_t Rebuilt() const { return rebuilt_; }

 private:
  static constexpr std::int64_t kNotRun = -2;  // SceneEdit::appliedAt of a foreign packet
  struct Pending {
    SceneEdit* edit;  // owned here until the audio thread has stamped it
    MsdProgram ops;   // a copy, for rebuilding the copy of the model
  };
  struct Logged {
    MsdProgram ops;
    std::int64_t at;  // ticks done when the live model ran it
  };
  void ApplyCopyOf(const MsdProgram& ops);
  void Resync();
  void Sync();
  void Rebase();  // when nothing is in flight: the copy becomes the base, the log is cleared

  Physics& Copy() const;
  std::function<std::unique_ptr<Physics>()> makeCopy_;
  mutable std::unique_ptr<Physics> copy_;
  std::unique_ptr<Physics> base_;  // null: the state at load
  const std::size_t linkCapacity_, massCapacity_;
  std::vector<Pending> inFlight_;
  std::vector<Logged> log_;
  std::int64_t copyTick_ = 0;
  std::uint64_t resyncs_ = 0, rebases_ = 0;
  std::atomic<std::int64_t> publishedTicks_{0};
  std::uint64_t installed_ = 0, rebuilt_ = 0, withoutPlan_ = 0;  // audio thread
};

}  // namespace msd
