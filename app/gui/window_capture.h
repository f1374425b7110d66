// Captures of the window for tests and the documentation's screenshots, kept out of the
// window's own code: a FrameHook that writes the back buffer as PNG once the model has been
// shown for 0.5 s and on the last frame, and each mass's window position to a layout file
// (ten times a second, atomically) so that a test can aim the pointer at a mass.
#pragma once

#include <chrono>
#include <string>

#include "app/gui/window.h"

namespace msd::gui {

struct CaptureOptions {
  std::string screenshot;       // the last frame, when the window closes
  std::string screenshotStart;  // a frame once the model has been shown for 0.5 s
  // "window W H", "view" (the model points under pixels 0,0 and 100,100), "links N", "widget
  // NAME X Y" per editor widget, then "mass ID X Y" per mass, window pixels.
  std::string layoutFile;
  bool Any() const {
    return !screenshot.empty() || !screenshotStart.empty() || !layoutFile.empty();
  }
};

class WindowCapture : public FrameHook {
 public:
  explicit WindowCapture(CaptureOptions options) : options_(std::move(options)) {}
  bool Any() const { return options_.Any(); }
  void OnFrame(const FrameView& frame) override;

 private:
  void WriteLayout(const FrameView& frame) const;
  CaptureOptions options_;
  bool startShot_ = false, lastShot_ = false;
  std::chrono::steady_clock::time_point lastLayout_{};
};

}  // namespace msd::gui
