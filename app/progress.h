#pragma once
// What a command tells the terminal about its work (docs/design.md, "Command-line contract"):
// a progress line that updates in place, only on a terminal and only for work past about 2 s,
// and the one line that ends every command that writes a file. --quiet turns both off.
#include <chrono>
#include <cstddef>
#include <span>
#include <string>

namespace msd::app {

class Progress {
 public:
  // `what` starts the line ("render", "check"). Shows nothing when `quiet` or when standard
  // error is not a terminal.
  Progress(std::string what, bool quiet);
  ~Progress();  // clears the line it drew
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `fraction` of the work done, 0 to 1. Drawn once the work has run 0.5 s and looks to take
  // over 2 s in all ($MSD_PROGRESS_AFTER seconds, for tests), then at most ten times a second.
  void Update(double fraction, const std::string& detail = "");
  void Clear();
  double Seconds() const;  // since construction
  bool Quiet() const { return quiet_; }

 private:
  std::string what_;
  bool quiet_;
  bool terminal_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// A sound's peak (of |x|) and how many samples lie beyond full scale (|x| > 1).
struct SoundLevel {
  double peak = 0;
  std::size_t beyondFullScale = 0;
};
SoundLevel MeasureLevel(std::span<const float> samples);
// 20 log10(peak), "-inf" for silence.
std::string Dbfs(double peak);

}  // namespace msd::app
