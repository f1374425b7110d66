// The state of a running scene, copied out for display (the GUI, `render --video`): mass
// positions, link endpoints, each mass's colour key from the mapping, and the §5.2
// descriptors. Its capacity is fixed by Reserve(), off the audio thread; filling it
// (ScenePlayer::Snapshot) then never allocates, so the audio thread can do it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/defs.h"

namespace msd {

struct SceneSnapshot {
  // Capacity. A scene larger than this is shown truncated (massCount <= massCapacity).
  int massCapacity = 0, linkCapacity = 0, dimsCapacity = 0;

  int dims = 0;
  int massCount = 0, linkCount = 0;
  std::int64_t tick = 0;     // the state after this many ticks
  double tickRate = 0;       // ticks per second
  int grabbed = -1;          // index of the held mass, or -1
  std::uint64_t serial = 0;  // incremented by each Snapshot(); 0: never filled

  // Per mass (index order), `dims` values a row: position on every axis.
  std::vector<float> position;
  std::vector<std::int32_t> massId;  // creation number
  // 0..1 along the partials (or heads, or degrees) the mass feeds, in mapping order: 0 is the
  // lowest (red), 1 the highest (white), as fig. 5.3. -1: the mass feeds nothing.
  std::vector<float> colour;
  std::vector<std::uint8_t> mobile;
  std::vector<std::int32_t> linkMass;  // 2 per link: mass indices

  // Descriptors (§5.2), per axis up to `dims`: mean and standard deviation of the masses'
  // positions and speeds (per tick), and of the links' lengths.
  float meanPosition[kMaxDims] = {}, stdPosition[kMaxDims] = {};
  float meanSpeed[kMaxDims] = {}, stdSpeed[kMaxDims] = {};
  float meanLength = 0, stdLength = 0;

  // Off the audio thread: allocates room for this many masses, links and axes.
  void Reserve(int masses, int links, int axes) {
    massCapacity = std::max(0, masses);
    linkCapacity = std::max(0, links);
    dimsCapacity = std::clamp(axes, 1, kMaxDims);
    position.assign(static_cast<std::size_t>(massCapacity) * dimsCapacity, 0.0f);
    massId.assign(massCapacity, -1);
    colour.assign(massCapacity, -1.0f);
    mobile.assign(massCapacity, 0);
    linkMass.assign(static_cast<std::size_t>(linkCapacity) * 2, 0);
  }

  float Position(int mass, int axis) const {
    return position[static_cast<std::size_t>(mass) * dims + axis];
  }
  double Seconds() const { return tickRate > 0 ? static_cast<double>(tick) / tickRate : 0.0; }
};

}  // namespace msd
