#include "app/gui/window_capture.h"

#include <cstdio>
#include <optional>

#include "app/gui/model_view.h"
#include "fileformats/atomic_file.h"
#include "fileformats/png_io.h"

namespace msd::gui {

void WindowCapture::WriteLayout(const FrameView& f) const {
  // The one write helper of every output (fileformats/atomic_file.h); a layout that cannot be
  // written is skipped.
  std::optional<render::OutputTarget> target;
  try {
    target.emplace(options_.layoutFile);
  } catch (const std::exception&) {
    return;
  }
  std::FILE* out = std::fopen(target->writePath().c_str(), "w");
  if (!out) return;
  std::fprintf(out, "window %d %d\n", f.width, f.height);
  // The view: the model point under pixels (0, 0) and (100, 100), for a test to aim at a point.
  float a[3] = {}, b[3] = {};
  std::int8_t axes[3];
  f.view.Unproject(0, 0, 0, a, axes);
  f.view.Unproject(100, 100, 0, b, axes);
  std::fprintf(out, "view %.6f %.6f %.6f %.6f\n", a[0], a[1], b[0], b[1]);
  std::fprintf(out, "links %d\n", f.snapshot.linkCount);
  for (const WidgetSpot& w : f.spots)
    std::fprintf(out, "widget %s %.1f %.1f\n", w.name.c_str(), w.x, w.y);
  for (int m = 0; m < f.snapshot.massCount; ++m) {
    const ScreenPoint p = f.view.Project(f.snapshot, m);
    std::fprintf(out, "mass %d %.1f %.1f\n", f.snapshot.massId[m], p.x, p.y);
  }
  if (std::fclose(out) != 0) return;
  try {
    target->Commit();
  } catch (const std::exception&) {
  }
}

void WindowCapture::OnFrame(const FrameView& f) {
  const auto now = std::chrono::steady_clock::now();
  if (f.fitted && !startShot_ && f.openSeconds > 0.5) {
    startShot_ = true;
    if (!options_.screenshotStart.empty())
      render::WritePng(options_.screenshotStart, f.readBackBuffer());
  }
  // The layout follows the view (it recentres on a drifting model).
  if (startShot_ && !options_.layoutFile.empty() &&
      now - lastLayout_ > std::chrono::milliseconds(100)) {
    lastLayout_ = now;
    WriteLayout(f);
  }
  if (f.last && !lastShot_ && !options_.screenshot.empty()) {
    render::WritePng(options_.screenshot, f.readBackBuffer());
    lastShot_ = true;
  }
}

}  // namespace msd::gui
