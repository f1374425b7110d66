// Grabbing and throwing masses (msd's grabMass): the scripted drags of a scene's gestures and
// the window's hand. A held mass follows the hand one tick at a time; let go, it keeps the
// speed of its last move, so it is thrown. Audio thread only; sized at construction.
#pragma once

#include <cstdint>
#include <vector>

#include "instruments/play/physics.h"
#include "instruments/play/scene_player.h"

namespace msd {

class GrabControl {
 public:
  explicit GrabControl(int dims);

  // A scripted grab (GestureDef kGrab): drag `mass` in a straight line to `to` over
  // `durationTicks`, then let go.
  void StartDrag(Physics& physics, int mass, const std::vector<double>& to,
                 std::int64_t durationTicks, std::int64_t ticks);
  // Before each Step: a pending throw's last move, then the drag's next point.
  void BeforeStep(Physics& physics, std::int64_t ticks);
  // After each Step: the release of a throw or of a finished drag, so the mass keeps the
  // speed of that Step.
  void AfterStep(Physics& physics);
  // Nothing for BeforeStep or AfterStep to do: no throw, drag or release pending.
  bool Idle() const { return !throwPending_ && !dragging_ && !releaseNext_; }

  // The window's hand (SceneCommand).
  void Grab(Physics& physics, const SceneCommand::Grab& c);
  void Move(Physics& physics, const SceneCommand::MoveGrab& c);
  void Release(Physics& physics);
  void Throw(Physics& physics, const SceneCommand::Throw& c, double tickRateHz);

 private:
  // The command's point on its axes; the other axes stay where the hand holds the mass.
  void OnAxes(const SceneCommand::Point& p, std::vector<double>& into) const;

  int dims_;
  bool dragging_ = false, releaseNext_ = false, throwPending_ = false;
  std::int64_t dragStart_ = 0, dragTicks_ = 1;
  std::vector<double> grabFrom_, grabTo_, point_;
  std::vector<double> hand_, throwTo_;  // where the hand holds the mass, all axes
};

}  // namespace msd
