// The model drawn on ImGui's background: links, masses (coloured by the partials they feed,
// fig. 5.3; the held one marked), and for N-D models a bar per axis of one mass.
#pragma once

#include <vector>

#include "app/gui/model_view.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

class ModelDrawing {
 public:
  void Draw(const SceneSnapshot& s, const ModelView& view);

 private:
  static int BarMass(const SceneSnapshot& s);  // the held mass, else the first mobile one
  std::vector<ScreenPoint> points_;            // kept between frames: no allocation once sized
  std::vector<int> order_;
};

}  // namespace msd::gui
