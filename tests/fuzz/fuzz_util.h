// Shared by the fuzz harnesses (tests/fuzz/README.md): a scratch folder for inputs that must be
// files, and a ScenePlayer run that checks the output stays finite.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd::fuzz {

// A folder of this process, for inputs that the code under test reads from files.
inline const std::filesystem::path& ScratchDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("msd_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string WriteScratch(const std::string& name, std::string_view bytes) {
  const std::string path = (ScratchDir() / name).string();
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

// A bug: report and abort, so that libFuzzer (or the corpus replay) keeps the input.
[[noreturn]] inline void Bug(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

inline void CheckFinite(std::span<const float> out) {
  for (float v : out)
    if (!std::isfinite(v)) Bug("non-finite output sample");
}

// The ticks RunScene plays at most: at the audio rate 512 samples are 512 ticks, which under
// ASan+UBSan cost seconds for a model the fuzz build's bounds accept (docs/reliability.md).
// At the default 200 Hz, 512 samples are 3 ticks: the bound is not reached.
inline constexpr std::int64_t kMaxRunTicks = 16;

// Builds a player and runs `samples` frames in blocks of 16, MIDI as given (frame 0 of the
// first block), until kMaxRunTicks ticks are done. Errors while building are the input's
// fault and return false.
inline bool RunScene(SceneDef def, int samples, std::span<const MidiMessage> midi = {}) {
  std::unique_ptr<ScenePlayer> player;
  try {
    player =
        std::make_unique<ScenePlayer>(std::make_shared<const Scene>(std::move(def)), 48000, 64);
  } catch (const std::exception&) {
    return false;
  }
  constexpr int kBlock = 16;
  std::vector<float> out(kBlock * static_cast<std::size_t>(player->Channels()));
  for (int done = 0; done < samples && player->Ticks() < kMaxRunTicks; done += kBlock) {
    player->Process(done == 0 ? midi : std::span<const MidiMessage>(), out, kBlock);
    CheckFinite(out);
  }
  return true;
}

// The bundled sine preset, for harnesses whose input is not a scene (MIDI, edits).
inline std::string SinePreset() {
  return std::string(MSD_SOURCE_DIR) + "/presets/sine/sine.toml";
}

}  // namespace msd::fuzz
