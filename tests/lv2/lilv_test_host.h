// An in-process LV2 host on lilv for the plugin's tests and benchmark: it loads the bundle,
// instantiates the plugin with urid:map, a worker and a log, connects every port, and runs
// it block by block. MIDI events go in at exact frames (an event at t seconds lands on frame
// round(t * rate), as `msdsynth render` places it).
//
// The worker is deferred, not threaded: jobs the plugin schedules are queued (in buffers
// allocated up front, so run() stays free of the host's allocations) and run by Settle() or
// after each block, on the calling thread; their responses reach the plugin after the next
// run(), as a host delivers them.
#pragma once

#include <lilv/lilv.h>
#include <lv2/atom/atom.h>
#include <lv2/urid/urid.h>
#include <lv2/worker/worker.h>

#include <cstdarg>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fileformats/midi_event.h"

namespace msd::lv2test {

inline constexpr const char* kPlugin = "https://msdsynth.org/lv2/instrument";
inline constexpr const char* kPlugin16 = "https://msdsynth.org/lv2/instrument-16";
inline constexpr const char* kNs = "https://msdsynth.org/lv2/instrument#";

class PluginWorld {
 public:
  // .../msdsynth.lv2/, and the plugin of the bundle to host (kPlugin or kPlugin16).
  explicit PluginWorld(const std::string& bundleDir, const char* pluginUri = kPlugin);
  ~PluginWorld();
  PluginWorld(const PluginWorld&) = delete;
  PluginWorld& operator=(const PluginWorld&) = delete;
  ::LilvWorld* World() const { return world_; }
  const LilvPlugin* Plugin() const { return plugin_; }
  LV2_URID_Map* Map() { return &map_; }
  LV2_URID_Unmap* Unmap() { return &unmap_; }
  LV2_URID Urid(const std::string& uri);
  std::vector<std::string> Presets() const;  // URIs

 private:
  static LV2_URID MapUri(LV2_URID_Map_Handle h, const char* uri);
  static const char* UnmapUrid(LV2_URID_Unmap_Handle h, LV2_URID urid);
  ::LilvWorld* world_ = nullptr;
  const LilvPlugin* plugin_ = nullptr;
  std::map<std::string, LV2_URID> ids_;
  std::vector<std::string> uris_;
  LV2_URID_Map map_{};
  LV2_URID_Unmap unmap_{};
};

// Counts, for the real-time test, the calls of the plugin's audio side.
struct AudioHooks {
  std::function<void()> enter, leave;  // around run() and the responses delivered after it
};

class TestInstance {
 public:
  TestInstance(PluginWorld& world, double rate, int maxBlock);
  ~TestInstance();
  TestInstance(const TestInstance&) = delete;
  TestInstance& operator=(const TestInstance&) = delete;

  void Activate();
  void Deactivate();
  // Control port by symbol (gain, tick_scale, macro1..8).
  void SetControl(const std::string& symbol, float value);
  // Queued for the next Run(), at `frame` inside that block.
  void QueueMidi(std::uint32_t frame, std::uint8_t status, std::uint8_t d1, std::uint8_t d2);
  void QueuePatchSet(const std::string& property, const std::string& value, bool path);
  // One block: the queued events in, `frames` out to left/right (appended), then the worker.
  // instrument-16's out_1 .. out_16 are appended to Outputs() (left and right stay empty).
  void Run(int frames, std::vector<float>* left, std::vector<float>* right);
  // Everything out_1 .. out_N played so far, one vector a port (instrument-16).
  const std::vector<std::vector<float>>& Outputs() const { return heard_; }
  // Runs the worker's jobs and delivers their responses until both queues are empty.
  void Settle();
  // Renders `seconds` at block size `block` with `midi` (seconds from now).
  void Render(double seconds, int block, const std::vector<render::TimedMidiEvent>& midi,
              std::vector<float>& left, std::vector<float>& right);
  void SetHooks(AudioHooks hooks) { hooks_ = std::move(hooks); }
  // State through lilv (with the worker as the restore's feature).
  void RestorePreset(const std::string& presetUri);
  LilvState* SaveState(const std::string& dir);  // caller frees; written under dir
  void Restore(const LilvState* state);
  std::string NotifyText() const { return notifyLog_; }  // patch:Set values seen on notify
  const std::vector<std::string>& Log() const { return log_; }

 private:
  struct Queue;
  static LV2_Worker_Status Schedule(LV2_Worker_Schedule_Handle h, std::uint32_t size,
                                    const void* data);
  static LV2_Worker_Status Respond(LV2_Worker_Respond_Handle h, std::uint32_t size,
                                   const void* data);
  static int LogPrintf(void* h, LV2_URID type, const char* fmt, ...);
  static int LogVprintf(void* h, LV2_URID type, const char* fmt, va_list ap);
  static void SetPortValue(const char* symbol, void* user, const void* value, std::uint32_t size,
                           std::uint32_t type);
  static const void* GetPortValue(const char* symbol, void* user, std::uint32_t* size,
                                  std::uint32_t* type);
  void RunJobs();
  void DeliverResponses();
  void ReadNotify();

  PluginWorld& world_;
  double rate_;
  LilvInstance* instance_ = nullptr;
  const LV2_Worker_Interface* worker_ = nullptr;
  std::unique_ptr<Queue> jobs_, responses_;
  std::vector<std::uint8_t> responseBuf_;
  LV2_Worker_Schedule schedule_{};
  struct LogFeature {
    void* handle;
    int (*printf)(void*, LV2_URID, const char*, ...);
    int (*vprintf)(void*, LV2_URID, const char*, va_list);
  } log_feature_{};
  std::vector<LV2_Feature> featureStore_;
  std::vector<const LV2_Feature*> features_;
  std::vector<float> controls_;
  std::map<std::string, std::uint32_t> controlIndex_;
  std::vector<float> outL_, outR_;
  std::vector<std::vector<float>> outN_, heard_;  // out_1 .. out_N: a block, and all so far
  std::vector<std::uint8_t> in_, notify_;
  std::uint32_t inUsed_ = 0;  // bytes of events queued in in_
  AudioHooks hooks_;
  std::string notifyLog_;
  std::vector<std::string> log_;
  int maxBlock_;
};

}  // namespace msd::lv2test
