#include "synth/io/sound_file.h"

#include <fcntl.h>
#include <samplerate.h>
#include <sndfile.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "synth/sample_rate.h"

namespace msd::synth {

namespace {

struct SndfileCloser {
  void operator()(SNDFILE* f) const { sf_close(f); }
};

[[noreturn]] void Fail(const std::string& what, const std::string& why) {
  throw SoundFileError(what + ": " + why);
}

// A sound source is a regular file of at most 1 GiB, opened without blocking
// (docs/reliability.md, "Inputs"; the rule of engine/input_file.h, which synth may not
// include): a FIFO, a device or a directory is refused by name.
int OpenSource(const std::string& name) {
  constexpr std::uint64_t kMaxBytes = std::uint64_t{1} << 30;
  const int fd = ::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) Fail(name, std::string("cannot open sound file: ") + std::strerror(errno));
  struct stat st {};
  const bool known = ::fstat(fd, &st) == 0;
  const char* kind = !known                 ? "cannot read its type"
                     : S_ISDIR(st.st_mode)  ? "is a directory, not a file"
                     : S_ISFIFO(st.st_mode) ? "is a FIFO, not a regular file"
                     : !S_ISREG(st.st_mode) ? "is a device, not a regular file"
                                            : nullptr;
  if (kind == nullptr && static_cast<std::uint64_t>(st.st_size) > kMaxBytes)
    kind = "is larger than 1 GiB";
  if (kind != nullptr) {
    ::close(fd);
    Fail(name, kind);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

}  // namespace

SoundBuffer Resample(const SoundBuffer& in, float targetRate, ResampleQuality quality,
                     const std::string& what) {
  const float rate = ClampSampleRate(targetRate);
  if (in.sampleRate == rate || in.frames == 0) {
    SoundBuffer copy = in;
    copy.sampleRate = rate;
    return copy;
  }
  const double ratio = static_cast<double>(rate) / in.sampleRate;
  SoundBuffer out;
  out.channels = in.channels;
  out.sampleRate = rate;
  const auto capacity =
      static_cast<std::size_t>(std::ceil(static_cast<double>(in.frames) * ratio)) + 16;
  out.samples.resize(capacity * static_cast<std::size_t>(in.channels));
  SRC_DATA data{};
  data.data_in = in.samples.data();
  data.input_frames = static_cast<long>(in.frames);
  data.data_out = out.samples.data();
  data.output_frames = static_cast<long>(capacity);
  data.src_ratio = ratio;
  data.end_of_input = 1;
  const int converter =
      quality == ResampleQuality::kBest ? SRC_SINC_BEST_QUALITY : SRC_SINC_MEDIUM_QUALITY;
  if (int err = src_simple(&data, converter, in.channels); err != 0) {
    Fail(what, std::string("cannot resample: ") + src_strerror(err));
  }
  out.frames = static_cast<std::size_t>(data.output_frames_gen);
  out.samples.resize(out.frames * static_cast<std::size_t>(out.channels));
  return out;
}

SoundBuffer LoadSoundFile(const std::filesystem::path& path, float targetRate,
                          ResampleQuality quality) {
  const std::string name = path.string();
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndfileCloser> file(
      sf_open_fd(OpenSource(name), SFM_READ, &info, SF_TRUE));
  if (!file) Fail(name, std::string("cannot open sound file: ") + sf_strerror(nullptr));
  if (info.channels != 1 && info.channels != 2) {
    Fail(name, std::to_string(info.channels) + " channels; only mono or stereo is supported");
  }
  if (info.frames <= 0) Fail(name, "sound file has no audio frames");
  if (info.samplerate <= 0) Fail(name, "sound file has no sample rate");
  if (info.samplerate < kMinSourceRate || info.samplerate > kMaxSourceRate)
    Fail(name, "sample rate " + std::to_string(info.samplerate) + " Hz is outside " +
                   std::to_string(kMinSourceRate) + " to " + std::to_string(kMaxSourceRate) +
                   " Hz");
  if (static_cast<double>(info.frames) / info.samplerate > kMaxSourceSeconds)
    Fail(name, std::to_string(info.frames) + " frames at " + std::to_string(info.samplerate) +
                   " Hz last more than 10 minutes");
  SoundBuffer raw;
  raw.channels = info.channels;
  raw.sampleRate = static_cast<float>(info.samplerate);
  raw.samples.resize(static_cast<std::size_t>(info.frames) *
                     static_cast<std::size_t>(info.channels));
  const sf_count_t got = sf_readf_float(file.get(), raw.samples.data(), info.frames);
  if (got != info.frames) {
    Fail(name, "sound file is truncated or corrupt: read " + std::to_string(got) + " of " +
                   std::to_string(info.frames) + " frames (" + sf_strerror(file.get()) + ")");
  }
  raw.frames = static_cast<std::size_t>(info.frames);
  return Resample(raw, targetRate, quality, name);
}

}  // namespace msd::synth
