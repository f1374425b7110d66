// The plugin's worker side: scenes loaded and freed, edits prepared, off the audio thread
// (docs/plugin.md). WorkResponse, on the audio thread, swaps a new scene in between blocks.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "instruments/edit/command_gate.h"
#include "instruments/scene/scene.h"
#include "lv2/instrument.h"
#include "lv2/instrument_jobs.h"

namespace msd::lv2 {

std::unique_ptr<LoadedScene> Instrument::Build(const SessionRecord& record) const {
  const std::string ext = std::filesystem::path(record.path).extension().string();
  if (ext != ".toml" && ext != ".msd")
    throw std::runtime_error(record.path +
                             ":0: scene: not a scene file (.toml) or msd script (.msd)");
  auto loaded = std::make_unique<LoadedScene>();
  // The file itself, not a host's link to it (lilv links a session's files into its folder):
  // a scene's relative paths (source.wav) are relative to where it really is.
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::canonical(record.path, ec);
  loaded->record.path = ec ? record.path : real.string();
  loaded->player =
      std::make_unique<ScenePlayer>(LoadScene(loaded->record.path), sampleRate_, maxBlock_);
  ScenePlayer& player = *loaded->player;
  player.SkipGestures();  // silent until the host plays it, after a preset change too
  for (const std::string& w : player.Warnings()) {
    if (hasLog_)
      lv2_log_warning(const_cast<LV2_Log_Logger*>(&logger_), "%s: warning: %s\n",
                      record.path.c_str(), w.c_str());
  }
  loaded->baseTickRate = player.TickRate();
  // The edits, in order, as `play`'s edit applies them (prepared on the player's copy, then
  // installed); no audio thread plays this player yet.
  CommandGate gate(player, [&player](const SceneCommand& c, std::int64_t) {
    player.Apply(c);
    return true;
  });
  for (const std::string& message : record.edits) {
    gate.Edit(message);
    player.CollectEdits();
    loaded->record.edits.push_back(message);
  }
  ApplyKnobs(*loaded);
  return loaded;
}

void Instrument::ApplyKnobs(LoadedScene& loaded) const {
  ScenePlayer& player = *loaded.player;
  for (int k = 0; k < kMacros; ++k) {
    const float v = macroValue_[k].load(std::memory_order_relaxed);
    if (v == v) player.Apply(SceneCommand::ControlChange{k + 1, v * 127.0f});  // set: not NaN
  }
  const float s = tickScaleValue_.load(std::memory_order_relaxed);
  if (s != 1.0f) player.Apply(SceneCommand::SetTickRate{loaded.baseTickRate * s});
}

LoadedScene* Instrument::Keep(std::unique_ptr<LoadedScene> loaded) {
  owned_.push_back(std::move(loaded));
  return owned_.back().get();
}

void Instrument::LogError(const std::string& line) const {
  if (hasLog_)
    lv2_log_error(const_cast<LV2_Log_Logger*>(&logger_), "%s\n", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
}

LV2_Worker_Status Instrument::Work(LV2_Worker_Respond_Function respond,
                                   LV2_Worker_Respond_Handle handle, std::uint32_t size,
                                   const void* data) {
  Job job;
  if (size < offsetof(Job, text) || size > sizeof(Job)) return LV2_WORKER_ERR_UNKNOWN;
  std::memcpy(&job, data, size);
  const std::string text(job.text, std::min<std::size_t>(job.size, size - offsetof(Job, text)));
  Reply reply;
  if (job.kind == kJobFree) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(owned_,
                  [&](const auto& l) { return l.get() == job.retired && l.get() != newest_; });
    return LV2_WORKER_SUCCESS;
  }
  if (job.kind == kJobEdit) {
    std::lock_guard<std::mutex> lock(mutex_);
    ScenePlayer& player = *newest_->player;
    player.CollectEdits();
    // The gate's post is the host's worker response, which carries the edit to run().
    CommandGate gate(player, [&](const SceneCommand& c, std::int64_t) {
      reply.kind = kReplyEdit;
      reply.edit = c.As<SceneCommand::Edit>()->edit;
      return respond(handle, sizeof reply, &reply) == LV2_WORKER_SUCCESS;
    });
    try {
      if (!gate.Edit(text).empty()) {  // taken back from the copy
        LogError("msdsynth.lv2: edit: the host's worker queue is full: " + text);
        return LV2_WORKER_ERR_NO_SPACE;
      }
    } catch (const std::exception& e) {
      LogError(std::string("msdsynth.lv2: ") + e.what());
      return LV2_WORKER_SUCCESS;
    }
    newest_->record.edits.push_back(text);
    return LV2_WORKER_SUCCESS;
  }
  SessionRecord record;
  if (job.kind == kJobLoad) {
    record.path = text;
  } else if (job.kind == kJobRestore) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pendingRestore_) return LV2_WORKER_SUCCESS;  // a later restore took it
    record = std::move(*pendingRestore_);
    pendingRestore_.reset();
  } else {
    return LV2_WORKER_ERR_UNKNOWN;
  }
  std::unique_ptr<LoadedScene> loaded;
  try {
    loaded = Build(record);  // the slow part, outside the lock
  } catch (const std::exception& e) {
    LogError(std::string(e.what()) + " (msdsynth.lv2: the scene playing goes on)");
    return LV2_WORKER_SUCCESS;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  reply.kind = kReplySwap;
  reply.loaded = Keep(std::move(loaded));
  if (respond(handle, sizeof reply, &reply) != LV2_WORKER_SUCCESS) {
    owned_.pop_back();
    LogError("msdsynth.lv2: scene: the host's worker queue is full: " + record.path);
    return LV2_WORKER_ERR_NO_SPACE;
  }
  newest_ = reply.loaded;
  if (stats_ && hasLog_)
    lv2_log_note(const_cast<LV2_Log_Logger*>(&logger_), "msdsynth.lv2: loaded %s\n",
                 record.path.c_str());
  return LV2_WORKER_SUCCESS;
}

LV2_Worker_Status Instrument::WorkResponse(std::uint32_t size, const void* data) noexcept {
  const ScopedRtProbe probe(probe_);
  if (size != sizeof(Reply)) return LV2_WORKER_ERR_UNKNOWN;
  Reply reply;
  std::memcpy(&reply, data, sizeof reply);
  if (reply.kind == kReplyEdit) {
    current_->player->Apply(SceneCommand::Edit{reply.edit});  // a foreign one is not run
    return LV2_WORKER_SUCCESS;
  }
  if (reply.kind != kReplySwap || !reply.loaded) return LV2_WORKER_ERR_UNKNOWN;
  // Between blocks: the new scene plays from the next run(); the old one goes to the worker.
  LoadedScene* old = current_;
  current_ = reply.loaded;
  replayHeld_ = true;
  notifyScene_ = true;
  ++swaps_;
  Job job;
  job.kind = kJobFree;
  job.retired = old;
  if (schedule_->schedule_work(schedule_->handle, JobBytes(job), &job) != LV2_WORKER_SUCCESS)
    ++jobsDropped_;  // freed at cleanup instead
  return LV2_WORKER_SUCCESS;
}

}  // namespace msd::lv2
