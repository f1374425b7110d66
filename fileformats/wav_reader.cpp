#include "fileformats/wav_reader.h"

#include <sndfile.h>

#include "fileformats/render_error.h"

namespace msd::render {

WavData ReadWav(const std::string& path) {
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (file == nullptr) throw RenderError(path, std::string("cannot read: ") + sf_strerror(nullptr));
  WavData data;
  data.sampleRate = info.samplerate;
  data.channels = info.channels;
  if (info.channels <= 0 || info.samplerate <= 0 || info.frames < 0) {
    sf_close(file);
    throw RenderError(path, "invalid header (channels, rate or length)");
  }
  data.interleaved.resize(static_cast<std::size_t>(info.frames) * info.channels);
  const sf_count_t got = sf_readf_float(file, data.interleaved.data(), info.frames);
  sf_close(file);
  if (got != info.frames) {
    throw RenderError(path, "truncated: read " + std::to_string(got) + " of " +
                                std::to_string(info.frames) + " frames");
  }
  return data;
}

std::vector<float> MixToMono(const WavData& data) {
  const std::size_t frames = data.frames();
  std::vector<float> mono(frames, 0.0f);
  if (data.channels == 1) {
    mono.assign(data.interleaved.begin(), data.interleaved.begin() + frames);
    return mono;
  }
  const float scale = 1.0f / static_cast<float>(data.channels);
  for (std::size_t f = 0; f < frames; ++f) {
    float sum = 0.0f;
    for (int c = 0; c < data.channels; ++c) sum += data.interleaved[f * data.channels + c];
    mono[f] = sum * scale;
  }
  return mono;
}

}  // namespace msd::render
