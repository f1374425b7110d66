#pragma once
// WAV (or 24-bit FLAC) output through libsndfile. The bytes depend only on the samples and the
// format: no PEAK chunk (it carries a timestamp), no other metadata. Files are written to
// an unused temporary name beside OUT.wav and renamed onto it when complete, or in place to a
// device (fileformats/atomic_file.h).

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "fileformats/atomic_file.h"

typedef struct sf_private_tag SNDFILE;

namespace msd::render {

enum class WavSampleFormat {
  kPcm24,    // default: 24-bit integer PCM, input clipped to [-1, 1]
  kFloat32,  // IEEE float, bit-exact with the input
};

enum class SoundContainer {
  kWav,
  kFlac,  // lossless; with kPcm24 only (the goldens of `msdsynth check`)
};

// FLAC's own limit (its frame header counts 1 to 8 channels); WAV has none of its own.
inline constexpr int kMaxFlacChannels = 8;

// More than two channels are written as WAVE_FORMAT_EXTENSIBLE (no speaker positions: every
// channel is a channel of its own); one or two as plain WAVE_FORMAT_PCM / IEEE_FLOAT.
struct WavFormat {
  int sampleRate = 48000;
  int channels = 2;
  WavSampleFormat sample = WavSampleFormat::kPcm24;
  SoundContainer container = SoundContainer::kWav;
};

// Writes interleaved frames (size must be a multiple of format.channels) to path.
// Throws RenderError naming path; on any failure path is left untouched and no .tmp remains.
void WriteWav(const std::string& path, const WavFormat& format, std::span<const float> interleaved);

// Streaming writer, e.g. for the recorder's writer thread. Not for the audio thread: Append does
// file I/O. One thread at a time: the object is not shared between threads.
class WavStreamWriter {
 public:
  WavStreamWriter() = default;
  ~WavStreamWriter();  // an unfinished file is discarded (its temporary is removed)
  WavStreamWriter(const WavStreamWriter&) = delete;
  WavStreamWriter& operator=(const WavStreamWriter&) = delete;

  // Creates the temporary file beside path. Throws RenderError naming path.
  void Open(const std::string& path, const WavFormat& format);
  // Appends interleaved frames (size a multiple of channels). Throws RenderError on a write error.
  void Append(std::span<const float> interleaved);
  // Closes the file and renames it onto path. Throws RenderError; the temporary is gone either way.
  void Finalize();
  // Closes and removes the unfinished file, leaving path untouched. Never throws.
  void Abandon() noexcept;

  bool isOpen() const { return file_ != nullptr; }
  std::size_t framesWritten() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  SNDFILE* file_ = nullptr;
  std::string path_;
  std::optional<OutputTarget> target_;
  int channels_ = 0;
  std::size_t frames_ = 0;
};

}  // namespace msd::render
