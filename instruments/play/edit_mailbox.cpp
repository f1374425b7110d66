#include "instruments/play/edit_mailbox.h"

#include <algorithm>
#include <string>

namespace msd {

EditMailbox::EditMailbox(const Physics& live)
    : makeCopy_(live.CloneAtLoadLater()),
      linkCapacity_(live.LinkCapacity()),
      massCapacity_(live.MassCapacity()) {}

Physics& EditMailbox::Copy() const {
  // Made at the first use: the state at load brought to the tick the copy follows, as Resync
  // does (no edit was prepared before, so none is logged). A player nobody edits never
  // copies its model.
  if (!copy_) {
    copy_ = makeCopy_();
    copy_->CatchUp(copyTick_);
  }
  return *copy_;
}

EditMailbox::~EditMailbox() {
  // The audio thread has let go of the player, and ran every packet posted to it before it
  // did (commands and player swaps share one queue), so every packet can be freed.
  for (const Pending& p : inFlight_) delete p.edit;
}

void EditMailbox::ApplyCopyOf(const MsdProgram& ops) {
  MsdProgram copy = ops;  // the copy of the model may take (move) its new names
  Copy().Apply(copy);
}

void EditMailbox::Resync() {
  if (base_)
    copy_ = base_->Clone();
  else
    copy_ = copy_ ? copy_->CloneAtLoad() : makeCopy_();
  for (const Logged& l : log_) {
    Copy().CatchUp(l.at);
    ApplyCopyOf(l.ops);
  }
  for (const Pending& p : inFlight_) {
    Copy().CatchUp(p.edit->preparedAt);
    ApplyCopyOf(p.ops);
  }
  Copy().CatchUp(copyTick_);
  ++resyncs_;
}

void EditMailbox::Sync() {
  bool diverged = false;
  std::size_t done = 0;
  for (; done < inFlight_.size(); ++done) {
    SceneEdit* e = inFlight_[done].edit;
    const std::int64_t at = e->appliedAt.load(std::memory_order_acquire);
    if (at == -1) break;  // not run yet; nor are the ones posted after it
    if (at >= 0) {
      diverged |= Copy().ScheduleChangesStructure(e->preparedAt, at);
      log_.push_back({std::move(inFlight_[done].ops), at});
    } else {
      diverged = true;  // not run on this player: the copy must forget it
    }
    delete e;
  }
  inFlight_.erase(inFlight_.begin(), inFlight_.begin() + static_cast<std::ptrdiff_t>(done));
  copyTick_ = std::max(copyTick_, publishedTicks_.load(std::memory_order_acquire));
  if (diverged) Resync();
  if (copy_) copy_->CatchUp(copyTick_);  // else Copy() catches it up when it makes it
  if (inFlight_.empty() && log_.size() >= kRebaseAfter) Rebase();
}

void EditMailbox::Rebase() {
  // Nothing in flight: every logged edit ran live, in the order the copy ran it (a
  // divergence was resynced above), so the copy is the live structure at copyTick_.
  base_ = Copy().Clone();
  log_.clear();
  ++rebases_;
}

std::vector<MsdOp> EditMailbox::ResolveAnswers(const MsdMessage& message) {
  Sync();
  MsdProgram program;
  try {
    Copy().Resolve(message, program);
  } catch (const ScriptError& err) {
    throw ScriptError(std::string("get: ") + err.what());
  }
  const auto answers = [](const MsdOp& op) {
    return op.verb == MsdVerb::kGet || op.verb == MsdVerb::kList || op.verb == MsdVerb::kInfos;
  };
  if (program.ops.empty() || !program.names.empty() ||
      !std::all_of(program.ops.begin(), program.ops.end(), answers))
    throw ScriptError("get: " + std::string(message.target.name.empty() ? "m" : "NAME") + ": '" +
                      message.target.name + "' is no mass or link of the model");
  return std::move(program.ops);
}

namespace {

// The messages that change a mass's sum(K)/M + 2 sum(D)/M (engine/stability.h).
bool ChangesStability(MsdVerb v) {
  switch (v) {
    case MsdVerb::kSetStiffness:
    case MsdVerb::kSetDamping:
    case MsdVerb::kSetGroundDamping:
    case MsdVerb::kSetMass:
    case MsdVerb::kSetMobile:
      return true;
    default:
      return CreatesElements(v);
  }
}

}  // namespace

SceneEdit* EditMailbox::Prepare(const MsdMessage& message, const void* owner) {
  Sync();
  if (inFlight_.size() >= static_cast<std::size_t>(kMaxInFlight))
    throw ScriptError("edit: queue: " + std::to_string(kMaxInFlight) +
                      " edits wait for the audio thread");
  auto e = std::make_unique<SceneEdit>();
  e->owner = owner;
  try {
    Copy().Resolve(message, e->program);  // throws before the copy changes
  } catch (const ScriptError& err) {
    throw ScriptError(std::string("edit: ") + err.what());
  }
  MsdProgram logged = e->program;
  const MsdCounters before = Copy().MessageCounters();
  const std::uint64_t structure = Copy().StructureVersion();
  // Live edits meet the load's checks (docs/reliability.md): one that makes a mass unstable,
  // as the loader would warn, is refused with the loader's words.
  const bool checked = ChangesStability(message.verb);
  const std::vector<std::string> unstable =
      checked ? Copy().StabilityWarnings() : std::vector<std::string>{};
  Copy().Apply(e->program);
  const MsdCounters after = Copy().MessageCounters();
  if (after.noRoom != before.noRoom || after.missing != before.missing) {
    Resync();  // the copy forgets what it did of it
    throw ScriptError(
        "edit: room: the scene's reserved room is used up (raise [model] reserve_masses or "
        "reserve_links)");
  }
  if (checked)
    for (const std::string& w : Copy().StabilityWarnings())
      if (std::find(unstable.begin(), unstable.end(), w) == unstable.end()) {
        Resync();
        throw ScriptError("edit: refused: " + w);
      }
  // A plan only when the structure changed (a parameter edit leaves the live plan valid).
  e->hasPlan = Copy().StructureVersion() != structure;
  if (e->hasPlan) Copy().CompilePlan(e->plan, linkCapacity_, massCapacity_);
  e->preparedAt = copyTick_;
  inFlight_.push_back({e.get(), std::move(logged)});
  return e.release();
}

void EditMailbox::Cancel(SceneEdit* edit) {
  auto it = std::find_if(inFlight_.begin(), inFlight_.end(),
                         [edit](const Pending& q) { return q.edit == edit; });
  if (it == inFlight_.end()) return;
  inFlight_.erase(it);
  delete edit;
  Resync();
}

int EditMailbox::Collect() {
  const std::size_t before = inFlight_.size();
  Sync();
  return static_cast<int>(before - inFlight_.size());
}

void EditMailbox::Receive(SceneEdit* e, const void* owner, Physics& live,
                          std::int64_t ticks) noexcept {
  if (e->owner != owner) {
    e->appliedAt.store(kNotRun, std::memory_order_release);
    return;
  }
  live.Apply(e->program);
  if (e->hasPlan) {
    e->installed = live.InstallPlan(e->plan);
  } else {  // the structure is as it was: the live plan holds (a stale one rebuilds anyway)
    e->installed = true;
    ++withoutPlan_;
  }
  ++(e->installed ? installed_ : rebuilt_);
  e->appliedAt.store(ticks, std::memory_order_release);  // the last touch: its owner frees it
}

}  // namespace msd
