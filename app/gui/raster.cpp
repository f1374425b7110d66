#include "app/gui/raster.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "fileformats/bitmap_font.h"

namespace msd::gui {

namespace {

void Blend(render::RgbImage& image, int x, int y, Rgba c, float coverage) {
  if (x < 0 || y < 0 || x >= image.width() || y >= image.height() || coverage <= 0) return;
  const float a = std::min(1.0f, coverage) * (c.a / 255.0f);
  const std::uint8_t* p = image.data() + (static_cast<std::size_t>(y) * image.width() + x) * 3;
  auto mix = [a](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + a * (over - under)));
  };
  image.Set(x, y, {mix(p[0], c.r), mix(p[1], c.g), mix(p[2], c.b)});
}

}  // namespace

void DrawLine(render::RgbImage& image, float x0, float y0, float x1, float y1, float width,
              Rgba colour) {
  // Coverage from the distance to the segment, one pixel of soft edge.
  const float half = 0.5f * width;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - half - 1));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + half + 1));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - half - 1));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + half + 1));
  const float dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = std::max(ya, 0); y <= std::min(yb, image.height() - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, image.width() - 1); ++x) {
      const float px = x + 0.5f - x0, py = y + 0.5f - y0;
      const float t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0f, 1.0f) : 0.0f;
      const float ex = px - t * dx, ey = py - t * dy;
      const float d = std::sqrt(ex * ex + ey * ey);
      Blend(image, x, y, colour, half + 0.5f - d);
    }
}

void FillDisc(render::RgbImage& image, float cx, float cy, float radius, Rgba colour) {
  const int xa = static_cast<int>(std::floor(cx - radius - 1)),
            xb = static_cast<int>(std::ceil(cx + radius + 1));
  const int ya = static_cast<int>(std::floor(cy - radius - 1)),
            yb = static_cast<int>(std::ceil(cy + radius + 1));
  for (int y = std::max(ya, 0); y <= std::min(yb, image.height() - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, image.width() - 1); ++x) {
      const float d = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
      Blend(image, x, y, colour, radius + 0.5f - d);
    }
}

void FillRect(render::RgbImage& image, float x, float y, float w, float h, Rgba colour) {
  for (int j = static_cast<int>(std::lround(y)); j < static_cast<int>(std::lround(y + h)); ++j)
    for (int i = static_cast<int>(std::lround(x)); i < static_cast<int>(std::lround(x + w)); ++i)
      Blend(image, i, j, colour, 1.0f);
}

int BarMass(const SceneSnapshot& s) {
  if (s.grabbed >= 0) return s.grabbed;
  for (int m = 0; m < s.massCount; ++m)
    if (s.mobile[m]) return m;
  return s.massCount > 0 ? 0 : -1;
}

void DrawModel(const SceneSnapshot& s, const ModelView& view, render::RgbImage& image) {
  image.FillRect(0, 0, image.width(), image.height(),
                 {kBackground.r, kBackground.g, kBackground.b});
  thread_local std::vector<ScreenPoint> at;
  thread_local std::vector<int> order;
  at.resize(s.massCount);
  for (int m = 0; m < s.massCount; ++m) at[m] = view.Project(s, m);
  for (int l = 0; l < s.linkCount; ++l) {
    const ScreenPoint a = at[s.linkMass[2 * l]], b = at[s.linkMass[2 * l + 1]];
    DrawLine(image, a.x, a.y, b.x, b.y, 1.5f, kLinkColour);
  }
  order.resize(s.massCount);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [](int a, int b) { return at[a].depth < at[b].depth; });  // far first
  const float r = view.MassRadius();
  for (int m : order) {
    FillDisc(image, at[m].x, at[m].y, r, MassColour(s.colour[m], s.mobile[m] != 0));
    if (m == s.grabbed) FillDisc(image, at[m].x, at[m].y, r * 0.45f, {30, 200, 255, 255});
  }
  if (view.HasBars()) {
    const ModelView::Rect b = view.Bars();
    const int bm = BarMass(s);
    const float slot = b.w / s.dims, mid = b.y + 0.5f * b.h;
    FillRect(image, b.x, mid, b.w, 1, kLinkColour);
    for (int a = 0; a < s.dims && bm >= 0; ++a) {
      const float v = std::clamp(s.Position(bm, a) / view.BarRange(), -1.0f, 1.0f);
      const float h = 0.45f * b.h * v;
      const float key = s.dims > 1 ? static_cast<float>(a) / (s.dims - 1) : 0.0f;
      FillRect(image, b.x + a * slot + 0.15f * slot, std::min(mid, mid - h), 0.7f * slot,
               std::max(1.0f, std::abs(h)), MassColour(key, true));
      if (a == view.axisX || a == view.axisY)
        FillRect(image, b.x + a * slot + 0.15f * slot, b.y + b.h - 6, 0.7f * slot, 3,
                 {30, 200, 255, 255});
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", s.Seconds());
  render::DrawText(image, 6, 6, text, {200, 200, 210});
}

}  // namespace msd::gui
