#include "fileformats/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "fileformats/render_error.h"

namespace msd::render {

std::string TempPathFor(const std::string& path) {
  return path + ".tmp";
}

void CommitTempFile(const std::string& path) {
  const std::string tmp = TempPathFor(path);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    DiscardTempFile(path);
    throw RenderError(
        path, std::string("cannot rename the finished file into place: ") + std::strerror(err));
  }
}

void DiscardTempFile(const std::string& path) noexcept {
  std::remove(TempPathFor(path).c_str());
}

}  // namespace msd::render
