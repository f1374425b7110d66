#pragma once
// Helpers for the tests of `msdsynth compare` and `msdsynth check`: real renders of the
// additive preset's scene, changed as TOML text, and the figures of a result line.

#include <cmath>
#include <cstdlib>
#include <regex>
#include <string>

#include "tests/cli/cli_util.h"

namespace msd::cli::test {

// presets/additive/additive.toml, or with `from` replaced by `to` (which must be there).
inline std::string AdditiveScene(const std::string& from = "", const std::string& to = "") {
  std::string text = ReadFile(std::string(MSD_PRESETS) + "/additive/additive.toml");
  if (from.empty()) return text;
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the additive scene has no '" << from << "'";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// Renders a scene text for `seconds` to DIR/NAME.wav; returns the path.
inline std::string RenderScene(const ScratchDir& dir, const std::string& name,
                               const std::string& scene, double seconds = 3.0) {
  const std::string toml = dir.Write(name + ".toml", scene);
  const std::string wav = dir.Path(name + ".wav");
  const Result r = RunMsdsynth(
      dir, "render '" + toml + "' --seconds " + std::to_string(seconds) + " -o '" + wav + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  return wav;
}

// Runs sox (scripts/setup.sh installs it); returns its exit status.
inline int Sox(const std::string& args) {
  return std::system(("sox " + args + " 2>/dev/null").c_str());
}

// The figures of "same|differs: mean M dB (tolerance D), worst frame W dB at T s (tolerance F),
// largest bin deviation B dB at HZ Hz".
struct Figures {
  bool parsed = false, same = false;
  double mean = 0, worst = 0, worstSeconds = 0, largest = 0, largestHz = 0;
};

inline Figures ParseLine(const std::string& text) {
  static const std::regex line(
      R"((same|differs): mean (\S+) dB \(tolerance \S+\), worst frame (\S+) dB at (\S+) s )"
      R"(\(tolerance \S+\), largest bin deviation (\S+) dB at (\S+) Hz)");
  std::smatch m;
  Figures f;
  if (!std::regex_search(text, m, line)) return f;
  f.parsed = true;
  f.same = m[1] == "same";
  f.mean = std::stod(m[2]);
  f.worst = std::stod(m[3]);
  f.worstSeconds = std::stod(m[4]);
  f.largest = std::stod(m[5]);
  f.largestHz = std::stod(m[6]);
  return f;
}

inline std::string FirstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

}  // namespace msd::cli::test
