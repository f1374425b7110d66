// The panel beside the model: the scene's clock and scheme, the view's controls, the link
// groups' K, D and L0, the tonic and CCs, and the live descriptors (§5.2). What it changes
// goes to the audio thread as SceneCommands.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "app/gui/model_view.h"
#include "app/gui/window.h"
#include "host/audio_engine.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

inline constexpr float kPanelWidth = 320;

class Editor;

class Panel {
 public:
  using Post = std::function<void(const SceneCommand&)>;
  void SetScene(const WindowScene& scene);  // the sliders start at the scene's values
  // One frame of the panel at the right edge of a w x h window.
  void Draw(const SceneSnapshot& s, const host::EngineStatus& status, ModelView& view, int w, int h,
            double fps, std::uint64_t droppedCommands, const Post& post, Editor* editor);

 private:
  void TickControls(const Post& post);

  WindowScene scene_;
  std::vector<std::array<float, 3>> groupValues_, groupInit_;
  std::vector<int> ccValues_;
  float tonic_ = 60;
  float tickRate_ = 100;
  int integrator_ = 0, substeps_ = 1;
};

}  // namespace msd::gui
