#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

// Sound-file loading for the granular voice (issue 3). This is the only part of synth/ that
// touches a file or a library outside the standard one; it lives in its own target,
// msd_synth_io, so the voices in msd_synth stay free of I/O.
// Off the audio thread only: it opens files and allocates.

namespace msd::synth {

// An owned, interleaved float sound at `sampleRate`.
struct SoundBuffer {
  std::vector<float> samples;  // frames * channels, interleaved
  std::size_t frames = 0;
  int channels = 0;  // 1 or 2
  float sampleRate = 0.0f;
};

// Thrown for any file that cannot be used. what() is one line naming the file, e.g.
// "sounds/x.wav: cannot open sound file: System error : No such file or directory."
class SoundFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ResampleQuality { kBest, kMedium };

// Limits of a source (docs/scenes.md), checked from the header before anything is allocated:
// a file's own rate, and its length (which resampling keeps).
inline constexpr int kMinSourceRate = 8000;
inline constexpr int kMaxSourceRate = 384000;
inline constexpr double kMaxSourceSeconds = 600.0;

// Reads WAV, FLAC, AIFF (anything libsndfile reads), mono or stereo, and converts it with
// libsamplerate to `targetRate` when the file's rate differs. targetRate is clamped to
// [22050, 192000] Hz like every unit's Init. Throws SoundFileError on a missing, corrupt or
// empty file, on more than two channels, on a short read, or outside the limits above.
SoundBuffer LoadSoundFile(const std::filesystem::path& path, float targetRate,
                          ResampleQuality quality = ResampleQuality::kBest);

// The resampling step alone, on interleaved frames (exposed for tests and generated sources).
// Throws SoundFileError with `what` as the name in the message when libsamplerate fails.
SoundBuffer Resample(const SoundBuffer& in, float targetRate, ResampleQuality quality,
                     const std::string& what);

}  // namespace msd::synth
