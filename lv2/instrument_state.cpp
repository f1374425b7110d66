// The plugin's state (docs/plugin.md): the scene's path (through the host's map_path), the
// edits applied since load, in order, and the macros that were set. Restore hands the load to
// the worker the host gives it (state:threadSafeRestore): the audio goes on meanwhile.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "lv2/instrument.h"
#include "lv2/instrument_jobs.h"

namespace msd::lv2 {

namespace {

const void* Feature(const LV2_Feature* const* features, const char* uri) {
  for (int i = 0; features && features[i]; ++i)
    if (std::strcmp(features[i]->URI, uri) == 0) return features[i]->data;
  return nullptr;
}

void FreePath(const LV2_State_Free_Path* freePath, char* path) {
  if (freePath)
    freePath->free_path(freePath->handle, path);
  else
    std::free(path);
}

}  // namespace

LV2_State_Status Instrument::Save(LV2_State_Store_Function store, LV2_State_Handle handle,
                                  const LV2_Feature* const* features) {
  SessionRecord record;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    record = newest_->record;
  }
  const auto* mapPath =
      static_cast<const LV2_State_Map_Path*>(Feature(features, LV2_STATE__mapPath));
  const auto* freePath =
      static_cast<const LV2_State_Free_Path*>(Feature(features, LV2_STATE__freePath));
  const std::uint32_t flags = LV2_STATE_IS_POD | LV2_STATE_IS_PORTABLE;
  char* abstract = mapPath ? mapPath->abstract_path(mapPath->handle, record.path.c_str()) : nullptr;
  const char* path = abstract ? abstract : record.path.c_str();
  const LV2_State_Status st =
      store(handle, uris_.scene, path, std::strlen(path) + 1, uris_.atomPath, flags);
  if (abstract) FreePath(freePath, abstract);
  if (st != LV2_STATE_SUCCESS) return st;
  std::string edits;
  for (const std::string& e : record.edits) edits += e + "\n";
  if (!edits.empty())
    store(handle, uris_.edits, edits.c_str(), edits.size() + 1, uris_.atomString, flags);
  for (int k = 0; k < kMacros; ++k) {
    const float v = macroValue_[k].load(std::memory_order_relaxed);
    if (!std::isnan(v)) store(handle, uris_.macro[k], &v, sizeof v, uris_.atomFloat, flags);
  }
  return LV2_STATE_SUCCESS;
}

LV2_State_Status Instrument::Restore(LV2_State_Retrieve_Function retrieve, LV2_State_Handle handle,
                                     const LV2_Feature* const* features) {
  std::size_t size = 0;
  std::uint32_t type = 0, flags = 0;
  auto record = std::make_unique<SessionRecord>();
  const void* scene = retrieve(handle, uris_.scene, &size, &type, &flags);
  if (!scene || (type != uris_.atomPath && type != uris_.atomString)) {
    record->path = bundlePath_ + "scenes/additive/additive.toml";
  } else {
    const std::string stored(static_cast<const char*>(scene),
                             strnlen(static_cast<const char*>(scene), size));
    const auto* mapPath =
        static_cast<const LV2_State_Map_Path*>(Feature(features, LV2_STATE__mapPath));
    const auto* freePath =
        static_cast<const LV2_State_Free_Path*>(Feature(features, LV2_STATE__freePath));
    char* absolute = mapPath ? mapPath->absolute_path(mapPath->handle, stored.c_str()) : nullptr;
    record->path = absolute ? absolute : stored;
    if (absolute) FreePath(freePath, absolute);
  }
  if (const void* edits = retrieve(handle, uris_.edits, &size, &type, &flags);
      edits && type == uris_.atomString) {
    std::istringstream lines(std::string(static_cast<const char*>(edits),
                                         strnlen(static_cast<const char*>(edits), size)));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) record->edits.push_back(line);
  }
  for (int k = 0; k < kMacros; ++k) {
    const void* v = retrieve(handle, uris_.macro[k], &size, &type, &flags);
    float value = std::nanf("");
    if (v && type == uris_.atomFloat && size == sizeof(float)) std::memcpy(&value, v, sizeof value);
    macroValue_[k].store(value, std::memory_order_relaxed);
  }
  // The load runs on the worker the host hands to restore (else the instance's).
  const auto* schedule =
      static_cast<const LV2_Worker_Schedule*>(Feature(features, LV2_WORKER__schedule));
  if (!schedule) schedule = schedule_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pendingRestore_ = std::move(record);
  }
  Job job;
  job.kind = kJobRestore;
  if (schedule->schedule_work(schedule->handle, JobBytes(job), &job) != LV2_WORKER_SUCCESS)
    return LV2_STATE_ERR_UNKNOWN;
  return LV2_STATE_SUCCESS;
}

}  // namespace msd::lv2
