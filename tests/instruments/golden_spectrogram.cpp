#include "tests/instruments/golden_spectrogram.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace msd::test {

namespace {

constexpr char kMagic[8] = {'M', 'S', 'D', 'S', 'P', 'E', 'C', '1'};
constexpr std::size_t kHeaderBytes = 8 + 5 * 4 + 4;

void PutU32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

std::uint32_t GetU32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

}  // namespace

bool RegenerateGoldens() {
  const char* env = std::getenv("MSD_GOLDEN");
  return env != nullptr && std::strcmp(env, "1") == 0;
}

std::string GoldenPath(const std::string& name) {
  return std::string(MSD_SOURCE_DIR) + "/tests/golden/" + name;
}

render::Spectrogram KeepBelow(const render::Spectrogram& s, double maxHz) {
  render::Spectrogram out = s;
  const int bins = std::min(s.bins(), static_cast<int>(std::floor(maxHz / s.binHz())) + 1);
  out.db = s.db.leftCols(bins);
  return out;
}

void WriteGolden(const std::string& path, const render::Spectrogram& s) {
  std::vector<unsigned char> bytes(std::begin(kMagic), std::end(kMagic));
  PutU32(bytes, static_cast<std::uint32_t>(std::lround(s.sampleRate)));
  PutU32(bytes, static_cast<std::uint32_t>(s.fftSize));
  PutU32(bytes, static_cast<std::uint32_t>(s.hop));
  PutU32(bytes, static_cast<std::uint32_t>(s.frames()));
  PutU32(bytes, static_cast<std::uint32_t>(s.bins()));
  std::uint32_t floorBits;
  std::memcpy(&floorBits, &s.floorDb, 4);
  PutU32(bytes, floorBits);
  for (int f = 0; f < s.frames(); ++f)
    for (int b = 0; b < s.bins(); ++b) {
      const long centi = std::lround(std::clamp(s.db(f, b), -327.0f, 327.0f) * 100.0f);
      const auto v = static_cast<std::uint16_t>(static_cast<std::int16_t>(centi));
      bytes.push_back(static_cast<unsigned char>(v & 0xFF));
      bytes.push_back(static_cast<unsigned char>(v >> 8));
    }
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(path + ": cannot write the golden spectrogram");
}

render::Spectrogram ReadGolden(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": no golden spectrogram (write one with MSD_GOLDEN=1)");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw std::runtime_error(path + ": not a golden spectrogram (bad magic)");
  const unsigned char* p = bytes.data() + 8;
  render::Spectrogram s;
  s.sampleRate = GetU32(p);
  s.fftSize = static_cast<int>(GetU32(p + 4));
  s.hop = static_cast<int>(GetU32(p + 8));
  const auto frames = static_cast<int>(GetU32(p + 12));
  const auto bins = static_cast<int>(GetU32(p + 16));
  const std::uint32_t floorBits = GetU32(p + 20);
  std::memcpy(&s.floorDb, &floorBits, 4);
  if (bytes.size() != kHeaderBytes + 2ull * frames * bins)
    throw std::runtime_error(path + ": truncated golden spectrogram");
  s.db.resize(frames, bins);
  const unsigned char* d = bytes.data() + kHeaderBytes;
  for (int f = 0; f < frames; ++f)
    for (int b = 0; b < bins; ++b, d += 2) {
      const auto v = static_cast<std::int16_t>(static_cast<std::uint16_t>(d[0] | d[1] << 8));
      s.db(f, b) = static_cast<float>(v) / 100.0f;
    }
  return s;
}

}  // namespace msd::test
