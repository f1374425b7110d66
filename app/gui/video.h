// `msdsynth render ... --video DIR`: the model's animation as a PNG sequence beside the WAV,
// in sync with it. Frame k (DIR/frame-00000.png, ...) shows the state sounding at k / fps
// seconds: the state after the last tick at or before that time.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "app/gui/model_view.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/scene_snapshot.h"

namespace msd::gui {

struct VideoOptions {
  std::string dir;  // created if missing
  double fps = 25;
  int width = 640, height = 480;
};

class VideoWriter {
 public:
  explicit VideoWriter(VideoOptions options);
  // Unless Keep() was called (the render succeeded), removes every frame written, and the
  // folder if this writer created it and it is left empty: a failed render leaves nothing.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  void Keep() { keep_ = true; }
  // After every tick (OfflineRenderOptions::tickObserver), on the rendering thread.
  void OnTick(const ScenePlayer& player);
  // Wraps another observer so that both run.
  std::function<void(const ScenePlayer&)> Observer(std::function<void(const ScenePlayer&)> also);
  // The WAV's length: no frame past it is written.
  void SetSeconds(double seconds) { limit_ = FrameCount(seconds, options_.fps); }
  int FramesWritten() const { return frame_; }
  // Frames for `seconds` of sound: ceil(seconds * fps).
  static int FrameCount(double seconds, double fps);
  // The path of frame k.
  std::string FramePath(int k) const;

 private:
  void Write();

  VideoOptions options_;
  SceneSnapshot snapshot_;
  ModelView view_;
  bool fitted_ = false;
  int frame_ = 0;
  int limit_ = -1;  // set by SetSeconds
  bool keep_ = false;
  bool createdDir_ = false;
};

}  // namespace msd::gui
