// The mouse as a hand: grab the mobile mass nearest the pointer, drag it, throw it on release
// with the drag's speed over its last 60 ms (SceneCommand::Throw: the engine moves it one tick
// at that speed and lets go, as msd grabMass). Right drag turns a 3-D view; the wheel zooms.
#pragma once

#include <imgui.h>

#include <cstdint>
#include <deque>
#include <functional>

#include "app/gui/model_view.h"
#include "app/gui/sdl_surface.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

class Hand {
 public:
  using Post = std::function<void(const SceneCommand&)>;
  // One frame: `now` in seconds since the window opened. Consumes pointer.pressed.
  void Update(const SceneSnapshot& s, ModelView& view, PointerState& pointer, double now,
              const Post& post);
  bool Holding() const { return held_; }
  void Drop() { held_ = false; }

 private:
  struct Sample {
    double t;
    float x, y;
  };
  // The time of the newest pointer move in the trail (a pointer held still, then let go,
  // throws nothing).
  double LastMoveTime(ImVec2 at) const;

  std::deque<Sample> trail_;
  bool held_ = false;
  int heldId_ = -1;
  float heldDepth_ = 0;
  ImVec2 lastSent_{0, 0};
};

}  // namespace msd::gui
