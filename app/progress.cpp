#include "app/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace msd::app {

namespace {

double Between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Work that looks to take longer than this many seconds shows a progress line: 2, or
// $MSD_PROGRESS_AFTER (0 to 60) so that a test can see the line without a long render.
double ProgressAfter() {
  static const double after = [] {
    const char* text = std::getenv("MSD_PROGRESS_AFTER");
    char* end = nullptr;
    const double v = text ? std::strtod(text, &end) : 2.0;
    return text && end != text && *end == 0 && v >= 0 && v <= 60 ? v : 2.0;
  }();
  return after;
}

}  // namespace

Progress::Progress(std::string what, bool quiet)
    : what_(std::move(what)),
      quiet_(quiet),
      terminal_(!quiet && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  Clear();
}

void Progress::Update(double fraction, const std::string& detail) {
  if (!terminal_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = Between(start_, now);
  const double after = ProgressAfter();
  const bool longWork = elapsed >= after || (elapsed >= std::min(0.5, after) && fraction > 0 &&
                                             elapsed / fraction > after);
  if (!drawn_ && !longWork) return;
  if (drawn_ && Between(last_, now) < std::min(0.1, after)) return;  // ten times a second
  last_ = now;
  drawn_ = true;
  const int percent = static_cast<int>(std::lround(std::fmin(1.0, std::fmax(0.0, fraction)) * 100));
  // \r and "erase to the end of the line": the line is drawn over in place.
  std::fprintf(stderr, "\r\033[K%s: %3d%%  %.1f s%s%s", what_.c_str(), percent, elapsed,
               detail.empty() ? "" : "  ", detail.c_str());
  std::fflush(stderr);
}

void Progress::Clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

double Progress::Seconds() const {
  return Between(start_, std::chrono::steady_clock::now());
}

SoundLevel MeasureLevel(std::span<const float> samples) {
  SoundLevel level;
  for (float x : samples) {
    const double a = std::fabs(static_cast<double>(x));
    if (a > level.peak) level.peak = a;
    level.beyondFullScale += a > 1.0;
  }
  return level;
}

std::string Dbfs(double peak) {
  if (!(peak > 0)) return "-inf dBFS";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f dBFS", 20.0 * std::log10(peak));
  return text;
}

}  // namespace msd::app
