#include "instruments/play/grab_control.h"

#include <algorithm>

namespace msd {

GrabControl::GrabControl(int dims)
    : dims_(dims), grabFrom_(dims), grabTo_(dims), point_(dims), hand_(dims), throwTo_(dims) {}

void GrabControl::StartDrag(Physics& physics, int mass, const std::vector<double>& to,
                            std::int64_t durationTicks, std::int64_t ticks) {
  physics.Grab(mass);
  for (int a = 0; a < dims_; ++a) {
    grabFrom_[a] = physics.MassValue(mass, a, 0);
    grabTo_[a] = to[a];
  }
  dragStart_ = ticks;
  dragTicks_ = durationTicks;
  dragging_ = true;
}

void GrabControl::BeforeStep(Physics& physics, std::int64_t ticks) {
  if (throwPending_) {  // one last move at the throw speed; let go after this Step
    throwPending_ = false;
    physics.MoveGrab(throwTo_.data());
    releaseNext_ = true;
  }
  if (!dragging_) return;
  const double t = std::min(1.0, static_cast<double>(ticks - dragStart_ + 1) / dragTicks_);
  for (int a = 0; a < dims_; ++a) point_[a] = grabFrom_[a] + t * (grabTo_[a] - grabFrom_[a]);
  physics.MoveGrab(point_.data());
  if (t >= 1.0) {
    releaseNext_ = true;
    dragging_ = false;
  } else if (releaseNext_) {
    releaseNext_ = false;
  }
}

void GrabControl::AfterStep(Physics& physics) {
  if (releaseNext_ && !dragging_) {
    physics.Release();
    releaseNext_ = false;
  }
}

void GrabControl::OnAxes(const SceneCommand::Point& p, std::vector<double>& into) const {
  for (int i = 0; i < 3; ++i)
    if (p.axes[i] >= 0 && p.axes[i] < dims_) into[p.axes[i]] = p.at[i];
}

void GrabControl::Grab(Physics& physics, const SceneCommand::Grab& c) {
  throwPending_ = false;
  if (c.mass >= 0) {
    for (int a = 0; a < dims_; ++a) hand_[a] = physics.MassValue(c.mass, a, 0);
    OnAxes(c.point, hand_);
    physics.Grab(c.mass);
    physics.MoveGrab(hand_.data());
  } else {
    std::fill(hand_.begin(), hand_.end(), 0.0);
    OnAxes(c.point, hand_);
    physics.GrabAt(hand_.data());
  }
}

void GrabControl::Move(Physics& physics, const SceneCommand::MoveGrab& c) {
  OnAxes(c.point, hand_);
  physics.MoveGrab(hand_.data());
}

void GrabControl::Release(Physics& physics) {
  throwPending_ = false;
  physics.Release();
}

void GrabControl::Throw(Physics& physics, const SceneCommand::Throw& c, double tickRateHz) {
  OnAxes(c.point, hand_);
  physics.MoveGrab(hand_.data());
  throwTo_ = hand_;  // same size: no allocation
  const double perTick = 1.0 / tickRateHz;
  for (int i = 0; i < 3; ++i)
    if (c.point.axes[i] >= 0 && c.point.axes[i] < dims_)
      throwTo_[c.point.axes[i]] += c.speed[i] * perTick;
  throwPending_ = true;
}

}  // namespace msd
