// How the model is laid out on screen, shared by the live window and the software rasteriser
// of `render --video`: 2-D as is, 3-D as a rotatable projection, N-D as a chosen pair of axes
// with a bar per axis beside it. Pixel coordinates, y down.
#pragma once

#include <array>
#include <cstdint>

#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

struct ScreenPoint {
  float x = 0, y = 0;
  float depth = 0;  // 3-D: distance along the view axis (larger is nearer)
};

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

// A mass's colour from its mapping key (fig. 5.3): red for the lowest partial to white for
// the highest; masses that feed nothing are blue-grey, fixed ones dark grey.
Rgba MassColour(float key, bool mobile);
inline constexpr Rgba kBackground{18, 20, 26, 255};
inline constexpr Rgba kLinkColour{95, 105, 125, 255};

class ModelView {
 public:
  // Fits the view to a snapshot (usually the first): the masses' bounding box with a margin,
  // the same scale on both screen axes. The view does not follow the masses afterwards, so a
  // drag or a throw is seen moving.
  void Fit(const SceneSnapshot& s);
  // Moves the view's centre a fraction `rate` (0..1) of the way to the masses' mean position
  // (§5.2 descriptor), so a model that drifts off stays in sight. Not while a mass is held:
  // the hand must stay where the pointer is.
  void Follow(const SceneSnapshot& s, float rate);
  // The canvas in pixels: the model plot, and for N-D scenes the bars on its right.
  void SetCanvas(float x, float y, float width, float height);

  int Dims() const { return dims_; }
  bool HasBars() const { return dims_ > 3; }
  // 3-D rotation, radians.
  float yaw = 0.6f, pitch = 0.35f;
  // N-D: the pair of axes shown (0-based).
  int axisX = 0, axisY = 1;
  float zoom = 1.0f;

  ScreenPoint Project(const SceneSnapshot& s, int mass) const;
  // The model point under a screen position, for grabbing: on the plot's axes (2-D: x, y;
  // N-D: axisX, axisY), or in 3-D at the given depth. Writes the model axes it set into
  // axes[] (-1 for unused) and their values into point[].
  void Unproject(float sx, float sy, float depth, float point[3], std::int8_t axes[3]) const;
  // Disc radius in pixels.
  float MassRadius() const;

  // The plot area, and the bar area (N-D), in pixels.
  struct Rect {
    float x = 0, y = 0, w = 0, h = 0;
  };
  Rect Plot() const { return plot_; }
  Rect Bars() const { return bars_; }
  // N-D bars: the range each axis's bar spans (model units, symmetric about centre).
  float BarRange() const { return barRange_; }

 private:
  void Layout();
  // View-space coordinates (before scaling) of a model point given on all axes.
  std::array<float, 3> Rotate(float x, float y, float z) const;

  int dims_ = 2;
  float centre_[kMaxDims] = {};
  float extent_ = 1.0f;  // half-size of the model box shown, model units
  float barRange_ = 1.0f;
  float canvasX_ = 0, canvasY_ = 0, canvasW_ = 640, canvasH_ = 480;
  Rect plot_, bars_;
};

}  // namespace msd::gui
