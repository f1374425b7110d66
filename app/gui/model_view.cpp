#include "app/gui/model_view.h"

#include <algorithm>
#include <cmath>

namespace msd::gui {

Rgba MassColour(float key, bool mobile) {
  if (!mobile) return {80, 80, 88, 255};
  if (key < 0) return {120, 140, 175, 255};
  // Red (255, 0, 0) to white (255, 255, 255) along the partials, as fig. 5.3.
  const auto c = static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(key, 0.0f, 1.0f)));
  return {255, c, c, 255};
}

void ModelView::Fit(const SceneSnapshot& s) {
  dims_ = std::max(1, s.dims);
  float lo[kMaxDims], hi[kMaxDims];
  for (int a = 0; a < dims_; ++a) {
    lo[a] = 1e30f;
    hi[a] = -1e30f;
  }
  for (int m = 0; m < s.massCount; ++m)
    for (int a = 0; a < dims_; ++a) {
      lo[a] = std::min(lo[a], s.Position(m, a));
      hi[a] = std::max(hi[a], s.Position(m, a));
    }
  float half = 0;
  for (int a = 0; a < dims_; ++a) {
    if (s.massCount == 0) lo[a] = hi[a] = 0;
    centre_[a] = 0.5f * (lo[a] + hi[a]);
    half = std::max(half, 0.5f * (hi[a] - lo[a]));
  }
  if (dims_ == 3) {  // any rotation must fit: the radius of the box
    float r2 = 0;
    for (int a = 0; a < 3; ++a) r2 += 0.25f * (hi[a] - lo[a]) * (hi[a] - lo[a]);
    half = std::sqrt(r2);
  }
  if (s.massCount == 0) half = 1.0f;  // an empty scene (the editor's --new): a unit box
  // A margin for the motion: masses at rest in a small box still move by about their spacing.
  extent_ = std::max(half * 1.35f, 0.25f);
  barRange_ = std::max(half * 2.0f, 0.1f);
  Layout();
}

void ModelView::Follow(const SceneSnapshot& s, float rate) {
  if (s.grabbed >= 0 || s.massCount == 0) return;
  for (int a = 0; a < dims_ && a < s.dims; ++a) {
    const float d = s.meanPosition[a] - centre_[a];
    // Only once the mean leaves the middle third of the view: a model at rest does not move.
    if (std::abs(d) > extent_ / 3) centre_[a] += rate * (d - std::copysign(extent_ / 3, d));
  }
}

void ModelView::SetCanvas(float x, float y, float width, float height) {
  canvasX_ = x;
  canvasY_ = y;
  canvasW_ = width;
  canvasH_ = height;
  Layout();
}

void ModelView::Layout() {
  if (HasBars()) {
    const float barsW = std::min(canvasW_ * 0.38f, 26.0f * dims_ + 20.0f);
    plot_ = {canvasX_, canvasY_, canvasW_ - barsW, canvasH_};
    bars_ = {canvasX_ + canvasW_ - barsW, canvasY_, barsW, canvasH_};
  } else {
    plot_ = {canvasX_, canvasY_, canvasW_, canvasH_};
    bars_ = {};
  }
}

std::array<float, 3> ModelView::Rotate(float x, float y, float z) const {
  // Yaw about the model's y (vertical) axis, then pitch about the screen's x axis.
  const float cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const float x1 = cy * x + sy * z, z1 = -sy * x + cy * z;
  const float y2 = cp * y - sp * z1, z2 = sp * y + cp * z1;
  return {x1, y2, z2};
}

float ModelView::MassRadius() const {
  return std::clamp(std::min(plot_.w, plot_.h) / 70.0f, 3.0f, 9.0f);
}

ScreenPoint ModelView::Project(const SceneSnapshot& s, int mass) const {
  const float scale = 0.5f * std::min(plot_.w, plot_.h) / extent_ * zoom;
  const float cx = plot_.x + 0.5f * plot_.w, cy = plot_.y + 0.5f * plot_.h;
  float u = 0, v = 0, depth = 0;
  if (dims_ == 1) {
    u = s.Position(mass, 0) - centre_[0];
  } else if (dims_ == 3) {
    const auto r = Rotate(s.Position(mass, 0) - centre_[0], s.Position(mass, 1) - centre_[1],
                          s.Position(mass, 2) - centre_[2]);
    u = r[0];
    v = r[1];
    depth = r[2];
  } else {
    const int ax = std::min(axisX, dims_ - 1), ay = std::min(axisY, dims_ - 1);
    u = s.Position(mass, ax) - centre_[ax];
    v = s.Position(mass, ay) - centre_[ay];
  }
  return {cx + scale * u, cy - scale * v, depth};
}

void ModelView::Unproject(float sx, float sy, float depth, float point[3],
                          std::int8_t axes[3]) const {
  const float scale = 0.5f * std::min(plot_.w, plot_.h) / extent_ * zoom;
  const float u = (sx - (plot_.x + 0.5f * plot_.w)) / scale;
  const float v = -(sy - (plot_.y + 0.5f * plot_.h)) / scale;
  axes[0] = axes[1] = axes[2] = -1;
  if (dims_ == 1) {
    axes[0] = 0;
    point[0] = centre_[0] + u;
  } else if (dims_ == 3) {
    // The inverse rotation (transpose) of (u, v, depth).
    const float cy = std::cos(yaw), sy2 = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    const float y = cp * v + sp * depth, z1 = -sp * v + cp * depth;
    const float x = cy * u - sy2 * z1, z = sy2 * u + cy * z1;
    for (int a = 0; a < 3; ++a) axes[a] = static_cast<std::int8_t>(a);
    point[0] = centre_[0] + x;
    point[1] = centre_[1] + y;
    point[2] = centre_[2] + z;
  } else {
    const int ax = std::min(axisX, dims_ - 1), ay = std::min(axisY, dims_ - 1);
    axes[0] = static_cast<std::int8_t>(ax);
    axes[1] = static_cast<std::int8_t>(ay);
    point[0] = centre_[ax] + u;
    point[1] = centre_[ay] + v;
  }
}

}  // namespace msd::gui
