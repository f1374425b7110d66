#pragma once
// WAV (and any other libsndfile-readable file) input as interleaved float frames.

#include <cstddef>
#include <string>
#include <vector>

namespace msd::render {

struct WavData {
  int sampleRate = 0;
  int channels = 0;
  std::vector<float> interleaved;  // frames() * channels samples, full scale is [-1, 1]

  std::size_t frames() const { return channels > 0 ? interleaved.size() / channels : 0; }
};

// Reads the whole file. Throws RenderError naming path when it is missing or unreadable.
WavData ReadWav(const std::string& path);

// Averages the channels of interleaved frames into one (the spectrogram's mix-down).
std::vector<float> MixToMono(const WavData& data);

}  // namespace msd::render
