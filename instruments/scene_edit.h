// A structural edit of a running scene, prepared off the audio thread (issue 6, "editing
// stays cheap"). The control thread resolves an msd message against its own copy of the
// model, applies it there, and compiles that copy's tick plan; the audio thread then applies
// the same few index-based operations to the live model and swaps the plan in, so it neither
// parses, allocates nor rebuilds. Only plain data crosses: the packet travels as a pointer
// in a SceneCommand and comes back to the control thread to be freed.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/model.h"

namespace msd {

struct EditOp {
  enum class Kind : std::uint8_t {
    kSetPower,
    kSetMinLength,
    kSetMaxLength,
    kSetGroundDamping,
    kSetMobile,
    kDeleteMass,
    kDeleteLink,
    kSetLinkKind,  // value: the LinkKind; direction: its vector (oriented kinds)
  };
  Kind kind = Kind::kSetPower;
  int index = 0;  // mass or link index at the time the operation runs
  double value = 0.0;
  std::array<double, kMaxDims> direction{};
};

struct SceneEdit {
  const void* owner = nullptr;  // the ScenePlayer it was prepared for
  std::vector<EditOp> ops;
  TickPlan plan;  // compiled for the structure after `ops`
  // For kSetLinkKind: the copy's side table after `ops` (a Model<S>::SideTable), swapped into
  // the live model; the live model's old one comes back in it, to be freed with the edit.
  std::shared_ptr<void> sideTable;
  bool installed = false;  // set by the audio thread: the plan matched and was swapped in
};

}  // namespace msd
