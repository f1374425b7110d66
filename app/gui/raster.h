// A tiny software rasteriser for `render --video` and the tests: masses as discs and links as
// lines, into an RGB image, laid out by the same ModelView as the live window. No SDL.
#pragma once

#include "app/gui/model_view.h"
#include "fileformats/rgb_image.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

// Anti-aliased primitives; coverage blends the colour over what is there.
void DrawLine(render::RgbImage& image, float x0, float y0, float x1, float y1, float width,
              Rgba colour);
void FillDisc(render::RgbImage& image, float cx, float cy, float radius, Rgba colour);
void FillRect(render::RgbImage& image, float x, float y, float w, float h, Rgba colour);

// The whole frame: background, links, masses (far ones first in 3-D), the N-D bars, and the
// time in the corner.
void DrawModel(const SceneSnapshot& s, const ModelView& view, render::RgbImage& image);

// The index of each bar's value for N-D scenes: the held mass, else the first mobile one.
int BarMass(const SceneSnapshot& s);

}  // namespace msd::gui
