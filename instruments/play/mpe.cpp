#include "instruments/play/mpe.h"

#include <algorithm>

namespace msd {

MpeZones::MpeZones(const MpeDef& def) noexcept : memberRange_(def.bendRange) {
  std::fill(std::begin(range_), std::end(range_), kChannelRange);
  if (def.zone) Configure(def.upper ? 15 : 0, def.members);
}

MpeZones::Role MpeZones::RoleOf(int ch) const noexcept {
  ch &= 15;
  if (lowerMembers_ > 0 && ch == 0) return Role::kMaster;
  if (upperMembers_ > 0 && ch == 15) return Role::kMaster;
  if (ch >= 1 && ch <= lowerMembers_) return Role::kMember;
  if (ch <= 14 && ch >= 15 - upperMembers_) return Role::kMember;
  return Role::kNone;
}

int MpeZones::MasterOf(int ch) const noexcept {
  ch &= 15;
  if (lowerMembers_ > 0 && ch <= lowerMembers_) return 0;
  if (upperMembers_ > 0 && ch >= 15 - upperMembers_) return 15;
  return -1;
}

void MpeZones::ResetRanges(int master) noexcept {
  range_[master] = kMasterRange;
  if (master == 0)
    for (int ch = 1; ch <= lowerMembers_; ++ch) range_[ch] = memberRange_;
  else
    for (int ch = 14; ch >= 15 - upperMembers_; --ch) range_[ch] = memberRange_;
}

void MpeZones::Configure(int master, int members) noexcept {
  if (master != 0 && master != 15) return;
  members = std::clamp(members, 0, 15);
  // The channels a zone gives up go back to no zone, at the plain channel range.
  const auto release = [this](int from, int to) {
    for (int ch = from; ch <= to; ++ch) range_[ch] = kChannelRange;
  };
  release(0, 15);
  if (master == 0) {
    lowerMembers_ = members;
    // The upper zone keeps what is left: 14 - members member channels beside its master.
    if (upperMembers_ > 0) upperMembers_ = std::max(0, std::min(upperMembers_, 14 - members));
  } else {
    upperMembers_ = members;
    if (lowerMembers_ > 0) lowerMembers_ = std::max(0, std::min(lowerMembers_, 14 - members));
  }
  if (lowerMembers_ > 0) ResetRanges(0);
  if (upperMembers_ > 0) ResetRanges(15);
}

void MpeZones::SetBendRange(int ch, double semitones) noexcept {
  semitones = std::clamp(semitones, 0.0, kMaxBendRange);
  if (RoleOf(ch) != Role::kMember) {
    range_[ch] = semitones;
    return;
  }
  const int master = MasterOf(ch);
  for (int c = 0; c < 16; ++c)
    if (c != master && MasterOf(c) == master) range_[c] = semitones;
}

bool MpeZones::ControlChange(int ch, int cc, int value) noexcept {
  ch &= 15;
  Rpn& r = rpn_[ch];
  switch (cc) {
    case 101:
      r.msb = value;
      return true;
    case 100:
      r.lsb = value;
      return true;
    case 6:  // Data Entry MSB: completes the RPN selected
      r.dataMsb = value;
      if (r.msb == 0 && r.lsb == 0) SetBendRange(ch, value);
      if (r.msb == 0 && r.lsb == 6 && (ch == 0 || ch == 15)) Configure(ch, value);
      return r.msb != 127 || r.lsb != 127;
    case 38:  // Data Entry LSB: the bend range's cents
      if (r.msb == 0 && r.lsb == 0) SetBendRange(ch, r.dataMsb + value / 100.0);
      return r.msb != 127 || r.lsb != 127;
    case 96:
    case 97:  // increment and decrement: not used by MPE; taken so they set nothing else
      return r.msb != 127 || r.lsb != 127;
    default:
      return false;
  }
}

}  // namespace msd
