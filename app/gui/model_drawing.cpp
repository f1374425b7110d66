#include "app/gui/model_drawing.h"

#include <imgui.h>

#include <algorithm>

namespace msd::gui {

namespace {
ImU32 ToImU32(Rgba c) {
  return IM_COL32(c.r, c.g, c.b, c.a);
}
}  // namespace

int ModelDrawing::BarMass(const SceneSnapshot& s) {
  if (s.grabbed >= 0) return s.grabbed;
  for (int m = 0; m < s.massCount; ++m)
    if (s.mobile[m]) return m;
  return s.massCount > 0 ? 0 : -1;
}

void ModelDrawing::Draw(const SceneSnapshot& s, const ModelView& view) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ModelView::Rect plot = view.Plot();
  dl->AddRectFilled({plot.x, plot.y}, {plot.x + plot.w, plot.y + plot.h}, ToImU32(kBackground));
  points_.resize(static_cast<std::size_t>(s.massCount));
  for (int m = 0; m < s.massCount; ++m) points_[m] = view.Project(s, m);
  for (int l = 0; l < s.linkCount; ++l) {
    const ScreenPoint& a = points_[s.linkMass[2 * l]];
    const ScreenPoint& b = points_[s.linkMass[2 * l + 1]];
    dl->AddLine({a.x, a.y}, {b.x, b.y}, ToImU32(kLinkColour), 1.5f);
  }
  order_.resize(points_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return points_[a].depth < points_[b].depth; });
  const float r = view.MassRadius();
  for (int m : order_) {
    dl->AddCircleFilled({points_[m].x, points_[m].y}, r,
                        ToImU32(MassColour(s.colour[m], s.mobile[m] != 0)), 20);
    if (m == s.grabbed)
      dl->AddCircleFilled({points_[m].x, points_[m].y}, r * 0.45f, IM_COL32(30, 200, 255, 255), 12);
  }
  if (!view.HasBars()) return;
  // N-D: a bar per axis, the shown pair marked.
  const ModelView::Rect b = view.Bars();
  dl->AddRectFilled({b.x, b.y}, {b.x + b.w, b.y + b.h}, IM_COL32(26, 28, 36, 255));
  const int bm = BarMass(s);
  const float slot = b.w / s.dims, mid = b.y + 0.5f * b.h;
  dl->AddLine({b.x, mid}, {b.x + b.w, mid}, ToImU32(kLinkColour));
  for (int a = 0; a < s.dims && bm >= 0; ++a) {
    const float v = std::clamp(s.Position(bm, a) / view.BarRange(), -1.0f, 1.0f);
    const float h = 0.45f * b.h * v;
    const float x0 = b.x + a * slot + 0.15f * slot;
    dl->AddRectFilled({x0, std::min(mid, mid - h)}, {x0 + 0.7f * slot, std::max(mid, mid - h) + 1},
                      ToImU32(MassColour(s.dims > 1 ? float(a) / (s.dims - 1) : 0, true)));
    if (a == view.axisX || a == view.axisY)
      dl->AddRectFilled({x0, b.y + b.h - 6}, {x0 + 0.7f * slot, b.y + b.h - 3},
                        IM_COL32(30, 200, 255, 255));
  }
}

}  // namespace msd::gui
