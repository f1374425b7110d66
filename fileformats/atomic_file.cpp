#include "fileformats/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <utility>
#include <vector>

#include "fileformats/render_error.h"

namespace msd::render {

namespace {

std::mutex& InputsMutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& Inputs() {
  static std::vector<std::string> inputs;
  return inputs;
}

}  // namespace

void RegisterInput(const std::string& path) noexcept {
  if (path.empty()) return;
  try {
    const std::lock_guard<std::mutex> lock(InputsMutex());
    Inputs().push_back(path);
  } catch (...) {
  }
}

void CheckNotAnInput(const std::string& path) {
  std::vector<std::string> inputs;
  {
    const std::lock_guard<std::mutex> lock(InputsMutex());
    inputs = Inputs();
  }
  for (const std::string& in : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(in, path, ec) && !ec)
      throw RenderError(path, "is an input of this command (" + in + "); write elsewhere");
  }
}

OutputTarget::OutputTarget(std::string path) : path_(std::move(path)) {
  CheckNotAnInput(path_);
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    write_ = path_;  // a device, FIFO or terminal: written in place
    return;
  }
  // An unused name beside path (same file system, so the rename is atomic), reserved with
  // O_EXCL so that no existing file is overwritten.
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const std::string name =
        path_ + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      write_ = name;
      return;
    }
    if (errno != EEXIST)
      throw RenderError(path_, std::string("cannot create the output: ") + std::strerror(errno));
  }
  throw RenderError(path_, "cannot find an unused temporary name beside it");
}

OutputTarget::OutputTarget(OutputTarget&& other) noexcept
    : path_(std::move(other.path_)), write_(std::move(other.write_)), done_(other.done_) {
  other.done_ = true;
}

OutputTarget::~OutputTarget() {
  Discard();
}

void OutputTarget::Commit() {
  if (done_) return;
  done_ = true;
  if (inPlace()) return;
  if (std::rename(write_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    std::remove(write_.c_str());
    throw RenderError(
        path_, std::string("cannot rename the finished file into place: ") + std::strerror(err));
  }
}

void OutputTarget::Discard() noexcept {
  if (done_) return;
  done_ = true;
  if (!inPlace()) std::remove(write_.c_str());
}

}  // namespace msd::render
