// libFuzzer harness: the sound-file loader of the granular source (libsndfile, the limits, the
// resampler), at a rate that forces resampling.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "synth/io/sound_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  const std::string path =
      fuzz::WriteScratch("in.wav", std::string(reinterpret_cast<const char*>(data), size));
  try {
    const synth::SoundBuffer b =
        synth::LoadSoundFile(path, 48000.0f, synth::ResampleQuality::kMedium);
    if (b.samples.size() != b.frames * static_cast<std::size_t>(b.channels))
      fuzz::Bug("sound buffer size disagrees with frames * channels");
  } catch (const std::exception&) {
  }
  return 0;
}
