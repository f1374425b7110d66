#pragma once
// A case of `msdsynth check`: a file STEM.check.toml naming a scene and how to render it,
// with its golden STEM.golden.flac beside it (docs/regression.md).
//
//   scene = "voice.toml"        # a path relative to the case file, or a bundled preset's name
//   midi = "song.mid"           # optional, relative to the case file (default: the scene's demo)
//   seconds = 8                 # optional (default: the scene's length)
//   rate = 48000                # optional
//   block = 256                 # optional: the callback's block size
//   tolerance_db = 0.5          # optional: the mean distance's tolerance
//   frame_tolerance_db = 3      # optional: the worst frame's tolerance
//   max_hz = 2000               # optional: compare the bins up to here (default: Nyquist)

#include <string>

#include "fileformats/sound_compare.h"
#include "fileformats/wav_reader.h"

namespace msd::render {

struct CheckCase {
  std::string file;    // the .check.toml
  std::string stem;    // its name without .check.toml
  std::string scene;   // a scene file's path, or a bundled preset's name
  std::string midi;    // a path, or "" for the scene's demo MIDI
  double seconds = 0;  // 0: the scene's default
  double rate = 48000;
  int block = 256;
  SoundCompareOptions compare;
  std::string golden;  // STEM.golden.flac beside the case file (GoldenPath: .wav past 8 ch)
};

// Throws std::runtime_error "FILE:LINE: FIELD: problem" on a malformed case.
CheckCase LoadCheckCase(const std::string& path);

// Renders the case through RenderOffline, exactly as `msdsynth render` does, with the samples
// clipped to [-1, 1] as the golden's 24-bit PCM stores them. Throws std::runtime_error.
WavData RenderCheckCase(const CheckCase& c);

// The golden of a render of `channels` channels: c.golden (STEM.golden.flac), or
// STEM.golden.wav past FLAC's 8 channels (24-bit WAVE_FORMAT_EXTENSIBLE).
std::string GoldenPath(const CheckCase& c, int channels);

// Writes the golden (24-bit FLAC, or WAV when `path` ends in .wav), atomically. Throws
// RenderError naming the file.
void WriteGolden(const std::string& path, const WavData& sound);

}  // namespace msd::render
