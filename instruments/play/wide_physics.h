// [scene] polyphony's copies laid out wide (engine/wide_model.h) behind one interface, in the
// scene's float or double: a lane per copy, ticked together a group of lanes at a time. Each
// lane is a ModelAccess (instruments/play/model_access.h) for its note's exciters, retuning and
// mics. Built off the audio thread (Physics::MakeWide); the rest allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "instruments/play/model_access.h"

namespace msd {

template <typename S>
class Model;

class WidePhysics {
 public:
  virtual ~WidePhysics() = default;
  virtual int Lanes() const = 0;
  virtual int GroupLanes() const = 0;  // lanes to a group: lane i is in group i / GroupLanes()
  virtual void ResetLane(int lane) noexcept = 0;  // its state at load
  // One tick of the groups whose bit is set (bit g: lanes g·GroupLanes() and up).
  virtual void Step(std::uint64_t groups) noexcept = 0;
  virtual ModelAccess& Lane(int lane) noexcept = 0;
  virtual const char* IsaName() const = 0;
  virtual std::uint64_t GuardEvents(int lane) const = 0;
};

// `lanes` copies of `atLoad` (Physics::MakeWide); null, with the reason, when the wide layout
// does not cover the model.
template <typename S>
std::unique_ptr<WidePhysics> MakeWidePhysics(const Model<S>& atLoad, int lanes, std::string* why);

}  // namespace msd
