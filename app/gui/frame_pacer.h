// The window's pace: about 60 frames a second (at least the 50 the display needs) without a
// vsync, which a virtual display may lack, and the measured rate over the last second.
#pragma once

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdint>

namespace msd::gui {

class FramePacer {
 public:
  using Clock = std::chrono::steady_clock;
  FramePacer() : opened_(Clock::now()), last_(opened_), rateStart_(opened_) {}

  // After a frame is drawn: counts it and sleeps until the next one is due.
  void FrameDone() {
    const auto now = Clock::now();
    ++frames_;
    ++rateFrames_;
    if (now - rateStart_ >= std::chrono::seconds(1)) {
      fps_ = rateFrames_ / std::chrono::duration<double>(now - rateStart_).count();
      rateFrames_ = 0;
      rateStart_ = now;
    }
    const auto next = last_ + std::chrono::microseconds(16600);
    if (next > Clock::now())
      SDL_Delay(static_cast<Uint32>(
          std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count()));
    last_ = std::max(next, Clock::now() - std::chrono::milliseconds(50));
  }
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - opened_).count(); }
  std::uint64_t Frames() const { return frames_; }
  double Fps() const { return fps_; }

 private:
  Clock::time_point opened_, last_, rateStart_;
  std::uint64_t frames_ = 0, rateFrames_ = 0;
  double fps_ = 0;
};

}  // namespace msd::gui
