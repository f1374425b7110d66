#include "fileformats/wav_writer.h"

#include <sndfile.h>

#include "fileformats/atomic_file.h"
#include "fileformats/render_error.h"

namespace msd::render {

namespace {

// Mono and stereo WAV stay plain WAVE_FORMAT_PCM / IEEE_FLOAT (their bytes are the goldens'
// and scripts/render_hashes.sh's); more channels are WAVE_FORMAT_EXTENSIBLE, as the WAV
// specification asks of them.
int SfFormat(WavSampleFormat sample, SoundContainer container, int channels) {
  if (container == SoundContainer::kFlac)
    return SF_FORMAT_FLAC |
           (sample == WavSampleFormat::kPcm24 ? SF_FORMAT_PCM_24 : SF_FORMAT_FLOAT);
  const int major = channels > 2 ? SF_FORMAT_WAVEX : SF_FORMAT_WAV;
  switch (sample) {
    case WavSampleFormat::kFloat32:
      return major | SF_FORMAT_FLOAT;
    case WavSampleFormat::kPcm24:
      break;
  }
  return major | SF_FORMAT_PCM_24;
}

}  // namespace

WavStreamWriter::~WavStreamWriter() {
  Abandon();
}

void WavStreamWriter::Open(const std::string& path, const WavFormat& format) {
  if (file_ != nullptr) throw RenderError(path, "WAV writer is already open on " + path_);
  if (format.sampleRate <= 0) throw RenderError(path, "sample rate must be positive");
  if (format.channels <= 0) throw RenderError(path, "channel count must be positive");
  if (format.container == SoundContainer::kFlac && format.channels > kMaxFlacChannels)
    throw RenderError(path, "FLAC holds at most " + std::to_string(kMaxFlacChannels) +
                                " channels, the sound has " + std::to_string(format.channels) +
                                " (write a .wav)");
  SF_INFO info{};
  info.samplerate = format.sampleRate;
  info.channels = format.channels;
  info.format = SfFormat(format.sample, format.container, format.channels);
  if (!sf_format_check(&info)) throw RenderError(path, "libsndfile refuses this sound format");
  OutputTarget target(path);
  SNDFILE* file = sf_open(target.writePath().c_str(), SFM_WRITE, &info);
  if (file == nullptr) {
    const std::string why = sf_strerror(nullptr);
    throw RenderError(path, "cannot create the sound file: " + why);
  }
  // The PEAK chunk holds a timestamp: without it the bytes depend only on the samples.
  sf_command(file, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
  // Out-of-range floats saturate instead of wrapping around in integer PCM.
  sf_command(file, SFC_SET_CLIPPING, nullptr, SF_TRUE);
  file_ = file;
  path_ = path;
  target_.emplace(std::move(target));
  channels_ = format.channels;
  frames_ = 0;
}

void WavStreamWriter::Append(std::span<const float> interleaved) {
  if (file_ == nullptr) throw RenderError(path_, "WAV writer is not open");
  if (interleaved.size() % static_cast<std::size_t>(channels_) != 0) {
    throw RenderError(path_, "sample count is not a multiple of the channel count");
  }
  const auto frames = static_cast<sf_count_t>(interleaved.size() / channels_);
  if (frames == 0) return;
  if (sf_writef_float(file_, interleaved.data(), frames) != frames) {
    const std::string why = sf_strerror(file_);
    Abandon();
    throw RenderError(path_, "write failed: " + why);
  }
  frames_ += static_cast<std::size_t>(frames);
}

void WavStreamWriter::Finalize() {
  if (file_ == nullptr) throw RenderError(path_, "WAV writer is not open");
  const int rc = sf_close(file_);
  file_ = nullptr;
  OutputTarget target = std::move(*target_);
  target_.reset();
  if (rc != 0) throw RenderError(path_, std::string("closing failed: ") + sf_error_number(rc));
  target.Commit();
}

void WavStreamWriter::Abandon() noexcept {
  if (file_ == nullptr) return;
  sf_close(file_);
  file_ = nullptr;
  target_.reset();  // removes the temporary
}

void WriteWav(const std::string& path, const WavFormat& format,
              std::span<const float> interleaved) {
  if (format.channels > 0 && interleaved.size() % static_cast<std::size_t>(format.channels) != 0) {
    throw RenderError(path, "sample count is not a multiple of the channel count");
  }
  WavStreamWriter writer;
  writer.Open(path, format);
  writer.Append(interleaved);
  writer.Finalize();
}

}  // namespace msd::render
