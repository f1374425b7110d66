#include "app/gui/video.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/gui/raster.h"
#include "fileformats/png_io.h"
#include "fileformats/render_error.h"

namespace msd::gui {

VideoWriter::VideoWriter(VideoOptions options) : options_(std::move(options)) {
  std::error_code ec;
  createdDir_ = std::filesystem::create_directories(options_.dir, ec);
  if (ec)
    throw std::runtime_error(options_.dir + ": cannot create the video folder: " + ec.message());
  view_.SetCanvas(0, 0, static_cast<float>(options_.width), static_cast<float>(options_.height));
}

VideoWriter::~VideoWriter() {
  if (keep_) return;
  std::error_code ec;
  for (int k = 0; k < frame_; ++k) std::filesystem::remove(FramePath(k), ec);
  if (createdDir_) std::filesystem::remove(options_.dir, ec);  // only if empty
}

int VideoWriter::FrameCount(double seconds, double fps) {
  return static_cast<int>(std::ceil(seconds * fps - 1e-9));
}

std::string VideoWriter::FramePath(int k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%05d.png", k);
  return (std::filesystem::path(options_.dir) / name).string();
}

void VideoWriter::OnTick(const ScenePlayer& player) {
  if (!fitted_) {
    snapshot_ = player.MakeSnapshot();
    view_.Fit(snapshot_);
    fitted_ = true;
  }
  // After t ticks, tick t-1 has run at sample floor((t-1) * rate / tickRate): its state sounds
  // from (t-1) / tickRate seconds until the next tick. Frame k is due once that time reaches
  // k / fps; write it from the newest state before any later tick replaces it.
  const std::int64_t done = static_cast<std::int64_t>(player.Counters().ticks);
  const double tickRate = player.TickRate();
  const double next = static_cast<double>(done) / tickRate;  // when the next tick's state starts
  while ((limit_ < 0 || frame_ < limit_) && frame_ / options_.fps < next - 1e-12 &&
         frame_ / options_.fps >= (done - 1) / tickRate - 1e-12) {
    player.Snapshot(snapshot_);
    view_.Follow(snapshot_, 0.15f);
    Write();
  }
}

std::function<void(const ScenePlayer&)> VideoWriter::Observer(
    std::function<void(const ScenePlayer&)> also) {
  return [this, also = std::move(also)](const ScenePlayer& p) {
    if (also) also(p);
    OnTick(p);
  };
}

void VideoWriter::Write() {
  render::RgbImage image(options_.width, options_.height, {0, 0, 0});
  DrawModel(snapshot_, view_, image);
  render::WritePng(FramePath(frame_), image);
  ++frame_;
}

}  // namespace msd::gui
