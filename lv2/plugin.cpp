// The LV2 entry points of https://msdsynth.org/lv2/instrument and instrument-16 (16 audio
// outputs): C glue around Instrument.
#include <lv2/core/lv2.h>
#include <lv2/state/state.h>
#include <lv2/worker/worker.h>

#include <cstdio>
#include <cstring>
#include <exception>

#include "lv2/instrument.h"

namespace {

using msd::lv2::Instrument;

Instrument* Self(LV2_Handle h) {
  return static_cast<Instrument*>(h);
}

LV2_Handle Instantiate(const LV2_Descriptor* descriptor, double rate, const char* bundlePath,
                       const LV2_Feature* const* features) {
  try {
    std::string bundle = bundlePath ? bundlePath : "";
    if (!bundle.empty() && bundle.back() != '/') bundle += '/';
    const bool wide = std::strcmp(descriptor->URI, msd::lv2::kPlugin16Uri) == 0;
    return new Instrument(rate, bundle, features, wide ? msd::lv2::kMaxOutputs : 2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return nullptr;
  }
}

void ConnectPort(LV2_Handle h, uint32_t port, void* data) {
  Self(h)->Connect(port, data);
}

void Activate(LV2_Handle h) {
  try {
    Self(h)->Activate();
  } catch (const std::exception& e) {  // the scene's file went away: the old player stays
    std::fprintf(stderr, "msdsynth.lv2: activate: %s\n", e.what());
  }
}

void Run(LV2_Handle h, uint32_t frames) {
  Self(h)->Run(frames);
}

void Cleanup(LV2_Handle h) {
  delete Self(h);
}

LV2_Worker_Status Work(LV2_Handle h, LV2_Worker_Respond_Function respond,
                       LV2_Worker_Respond_Handle handle, uint32_t size, const void* data) {
  try {
    return Self(h)->Work(respond, handle, size, data);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "msdsynth.lv2: worker: %s\n", e.what());
    return LV2_WORKER_ERR_UNKNOWN;
  }
}

LV2_Worker_Status WorkResponse(LV2_Handle h, uint32_t size, const void* data) {
  return Self(h)->WorkResponse(size, data);
}

LV2_State_Status Save(LV2_Handle h, LV2_State_Store_Function store, LV2_State_Handle handle,
                      uint32_t, const LV2_Feature* const* features) {
  try {
    return Self(h)->Save(store, handle, features);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "msdsynth.lv2: save: %s\n", e.what());
    return LV2_STATE_ERR_UNKNOWN;
  }
}

LV2_State_Status Restore(LV2_Handle h, LV2_State_Retrieve_Function retrieve,
                         LV2_State_Handle handle, uint32_t, const LV2_Feature* const* features) {
  try {
    return Self(h)->Restore(retrieve, handle, features);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "msdsynth.lv2: restore: %s\n", e.what());
    return LV2_STATE_ERR_UNKNOWN;
  }
}

const void* ExtensionData(const char* uri) {
  static const LV2_Worker_Interface worker = {Work, WorkResponse, nullptr};
  static const LV2_State_Interface state = {Save, Restore};
  if (std::strcmp(uri, LV2_WORKER__interface) == 0) return &worker;
  if (std::strcmp(uri, LV2_STATE__interface) == 0) return &state;
  return nullptr;
}

const LV2_Descriptor kDescriptor = {
    msd::lv2::kPluginUri, Instantiate, ConnectPort, Activate, Run, nullptr, Cleanup, ExtensionData};
const LV2_Descriptor kDescriptor16 = {
    msd::lv2::kPlugin16Uri, Instantiate, ConnectPort, Activate, Run, nullptr, Cleanup,
    ExtensionData};

}  // namespace

extern "C" LV2_SYMBOL_EXPORT const LV2_Descriptor* lv2_descriptor(uint32_t index) {
  return index == 0 ? &kDescriptor : index == 1 ? &kDescriptor16 : nullptr;
}
