#include "fileformats/wav_reader.h"

#include <sndfile.h>

#include "fileformats/input_file.h"
#include "fileformats/render_error.h"

namespace msd::render {

WavData ReadWav(const std::string& path) {
  SF_INFO info{};
  std::string why;
  const int fd = OpenInputFile(path, kMaxWavFileBytes, why);  // no FIFO, device or directory
  if (fd < 0) throw RenderError(path, why.starts_with("cannot open") ? "cannot read: " + why : why);
  SNDFILE* file = sf_open_fd(fd, SFM_READ, &info, SF_TRUE);
  if (file == nullptr) throw RenderError(path, std::string("cannot read: ") + sf_strerror(nullptr));
  // H22: a WAV named .flac was read as a golden. The name's kind is the file's kind.
  const int major = info.format & SF_FORMAT_TYPEMASK;
  const auto endsWith = [&](const char* e) {
    const std::string x(e);
    return path.size() >= x.size() && path.compare(path.size() - x.size(), x.size(), x) == 0;
  };
  const char* named = endsWith(".flac") ? "FLAC" : endsWith(".wav") ? "WAV" : nullptr;
  if ((named && named[0] == 'F' && major != SF_FORMAT_FLAC) ||
      (named && named[0] == 'W' && major != SF_FORMAT_WAV && major != SF_FORMAT_WAVEX &&
       major != SF_FORMAT_RF64)) {
    sf_close(file);
    throw RenderError(path, std::string("named .") + (named[0] == 'F' ? "flac" : "wav") +
                                " but not a " + named + " file");
  }
  WavData data;
  data.sampleRate = info.samplerate;
  data.channels = info.channels;
  if (info.channels <= 0 || info.samplerate <= 0 || info.frames < 0) {
    sf_close(file);
    throw RenderError(path, "invalid header (channels, rate or length)");
  }
  if (static_cast<long long>(info.frames) * info.channels > kMaxWavSamples) {
    sf_close(file);
    throw RenderError(path, std::to_string(info.frames) + " frames of " +
                                std::to_string(info.channels) + " channels: more than " +
                                std::to_string(kMaxWavSamples) + " samples (512 MB)");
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
