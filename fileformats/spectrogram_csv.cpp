#include "fileformats/spectrogram_csv.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

#include "fileformats/atomic_file.h"
#include "fileformats/render_error.h"

namespace msd::render {

namespace {

void AppendFixed(std::string& line, double value, int decimals) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  line.append(buffer, result.ptr);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void WriteSpectrogramCsv(const std::string& path, const Spectrogram& spectrogram,
                         CsvLayout layout) {
  OutputTarget target(path);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(target.writePath().c_str(), "wb"));
  if (!file)
    throw RenderError(path, std::string("cannot create CSV file: ") + std::strerror(errno));

  std::string line;
  bool ok = true;
  auto flush = [&] {
    ok = ok && std::fwrite(line.data(), 1, line.size(), file.get()) == line.size();
    line.clear();
  };
  if (layout == CsvLayout::kLong) {
    line = "time_s,freq_hz,db\n";
    for (int f = 0; f < spectrogram.frames(); ++f) {
      for (int b = 0; b < spectrogram.bins(); ++b) {
        AppendFixed(line, spectrogram.FrameSeconds(f), 6);
        line += ',';
        AppendFixed(line, spectrogram.BinFrequency(b), 3);
        line += ',';
        AppendFixed(line, spectrogram.db(f, b), 2);
        line += '\n';
      }
      flush();
    }
  } else {
    line = "time_s";
    for (int b = 0; b < spectrogram.bins(); ++b) {
      line += ',';
      AppendFixed(line, spectrogram.BinFrequency(b), 3);
    }
    line += '\n';
    for (int f = 0; f < spectrogram.frames(); ++f) {
      AppendFixed(line, spectrogram.FrameSeconds(f), 6);
      for (int b = 0; b < spectrogram.bins(); ++b) {
        line += ',';
        AppendFixed(line, spectrogram.db(f, b), 2);
      }
      line += '\n';
      flush();
    }
  }
  flush();
  const int closeRc = std::fclose(file.release());
  if (!ok || closeRc != 0) throw RenderError(path, "write failed");
  target.Commit();
}

}  // namespace msd::render
