#include "app/gui/hand.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace msd::gui {

double Hand::LastMoveTime(ImVec2 at) const {
  for (auto it = trail_.rbegin(); it != trail_.rend(); ++it)
    if (it->x != at.x || it->y != at.y) return it->t;
  return trail_.empty() ? 0.0 : trail_.front().t;
}

void Hand::Update(const SceneSnapshot& s, ModelView& view, PointerState& pointer, double now,
                  const Post& post) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mp = pointer.at;
  const bool overPanel = mp.x >= view.Plot().x + view.Plot().w || io.WantCaptureMouse;
  const bool clicked = pointer.pressed;
  pointer.pressed = false;
  if (!held_ && clicked && !overPanel) {
    int best = -1;
    float bestD = 4.0f * view.MassRadius() + 8.0f;
    for (int m = 0; m < s.massCount; ++m) {
      if (!s.mobile[m]) continue;
      const ScreenPoint p = view.Project(s, m);
      const float d = std::hypot(p.x - mp.x, p.y - mp.y);
      if (d < bestD) bestD = d, best = m;
    }
    if (best >= 0) {
      held_ = true;
      heldId_ = s.massId[best];
      heldDepth_ = view.Project(s, best).depth;
      SceneCommand::Grab c;
      c.mass = heldId_;
      view.Unproject(mp.x, mp.y, heldDepth_, c.point.at, c.point.axes);
      post(c);
      // Model time is the recording's time (tick / tick rate): tests line the two up.
      std::fprintf(stderr, "msdsynth: gui: grab mass %d at %.3f s\n", heldId_, s.Seconds());
      trail_.clear();
      trail_.push_back({now, mp.x, mp.y});
      lastSent_ = mp;
    }
  } else if (held_ && pointer.leftDown) {
    if (mp.x != lastSent_.x || mp.y != lastSent_.y) {
      SceneCommand::MoveGrab c;
      view.Unproject(mp.x, mp.y, heldDepth_, c.point.at, c.point.axes);
      post(c);
      lastSent_ = mp;
    }
    trail_.push_back({now, mp.x, mp.y});
    while (trail_.size() > 2 && now - trail_.front().t > 0.06) trail_.pop_front();
  } else if (held_) {
    held_ = false;
    SceneCommand::Throw c;
    view.Unproject(mp.x, mp.y, heldDepth_, c.point.at, c.point.axes);
    trail_.push_back({now, mp.x, mp.y});
    const Sample& a = trail_.front();
    const double dt = now - a.t;
    if (dt > 1e-3 && now - LastMoveTime(mp) < 0.1) {
      float from[3];
      std::int8_t axes[3];
      view.Unproject(a.x, a.y, heldDepth_, from, axes);
      for (int i = 0; i < 3; ++i)
        if (c.point.axes[i] >= 0) c.speed[i] = static_cast<float>((c.point.at[i] - from[i]) / dt);
    }
    post(c);
    std::fprintf(stderr, "msdsynth: gui: throw mass %d at %.3f s, speed %.3g %.3g %.3g /s\n",
                 heldId_, s.Seconds(), c.speed[0], c.speed[1], c.speed[2]);
  }
  if (view.Dims() == 3 && ImGui::IsMouseDragging(1) && !io.WantCaptureMouse) {
    view.yaw += io.MouseDelta.x * 0.01f;
    view.pitch = std::clamp(view.pitch + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
  }
  if (io.MouseWheel != 0 && !io.WantCaptureMouse)
    view.zoom = std::clamp(view.zoom * std::pow(1.1f, io.MouseWheel), 0.1f, 20.0f);
}

}  // namespace msd::gui
