// MPE zones (docs/mpe.md; the MIDI Association's MIDI Polyphonic Expression specification,
// v1.0): which channel is a zone's master, which are its members, and the pitch bend range of
// each channel, as set by [mpe] in the scene and by the controller's RPNs.
//
// - The lower zone's master is channel 1 (index 0), its members 2, 3, ... upwards; the upper
//   zone's master is channel 16 (index 15), its members 15, 14, ... downwards.
// - An MPE Configuration Message is RPN 6 (CC 101 = 0, CC 100 = 6) with the member count in
//   Data Entry (CC 6), on channel 1 (the lower zone) or 16 (the upper). 0 members turns the
//   zone off. When the two zones would overlap, the one configured last keeps its members and
//   the other shrinks to the channels left (none: it is off). A configuration resets the
//   zone's bend ranges: its members to 48 semitones (or [mpe] bend_range), its master to 2.
// - RPN 0 (pitch bend sensitivity, semitones in CC 6, cents in CC 38) on a member channel
//   sets the range of every member of its zone; on a master, or a channel in no zone, that
//   channel's range.
// Plain data: every call is noexcept and allocates nothing (audio thread).
#pragma once

#include <cstdint>

#include "instruments/scene/scene.h"

namespace msd {

class MpeZones {
 public:
  enum class Role : std::uint8_t { kNone, kMaster, kMember };
  static constexpr double kMasterRange = 2.0;   // semitones: the MIDI default
  static constexpr double kChannelRange = 2.0;  // a channel in no zone

  explicit MpeZones(const MpeDef& def) noexcept;

  // A control change on channel `ch` (0..15). True when it was part of an RPN (CC 100, 101,
  // 6, 38, 96, 97), which it may have completed: a zone or a bend range changed.
  bool ControlChange(int ch, int cc, int value) noexcept;
  // An MPE Configuration Message: `members` (0..15) for the zone whose master is `master`
  // (0 or 15).
  void Configure(int master, int members) noexcept;

  Role RoleOf(int ch) const noexcept;
  // The master channel of the zone `ch` belongs to (0 or 15), or -1.
  int MasterOf(int ch) const noexcept;
  bool AnyZone() const noexcept { return lowerMembers_ > 0 || upperMembers_ > 0; }
  int LowerMembers() const noexcept { return lowerMembers_; }
  int UpperMembers() const noexcept { return upperMembers_; }
  // The channel's pitch bend range, semitones.
  double BendRange(int ch) const noexcept { return range_[ch & 15]; }

 private:
  void ResetRanges(int master) noexcept;
  void SetBendRange(int ch, double semitones) noexcept;
  struct Rpn {
    int msb = 127, lsb = 127;  // 127/127: the null RPN
    int dataMsb = 0;
  };
  double memberRange_;
  int lowerMembers_ = 0, upperMembers_ = 0;
  double range_[16];
  Rpn rpn_[16];
};

}  // namespace msd
