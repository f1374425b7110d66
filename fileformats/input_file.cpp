#include "fileformats/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace msd::render {

namespace {

const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

}  // namespace

int OpenInputFile(const std::string& path, std::uint64_t maxBytes, std::string& why) {
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting for one.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    why = std::string("cannot open (") + std::strerror(errno) + ")";
    return -1;
  }
  struct stat st {};
  const bool known = ::fstat(fd, &st) == 0;
  if (!known || !S_ISREG(st.st_mode)) {
    why = known ? KindOf(st.st_mode) : "cannot read its type";
    ::close(fd);
    return -1;
  }
  if (static_cast<std::uint64_t>(st.st_size) > maxBytes) {
    why = "is " + std::to_string(st.st_size) + " bytes; at most " + std::to_string(maxBytes) +
          " (" + std::to_string(maxBytes >> 20) + " MB)";
    ::close(fd);
    return -1;
  }
  // A regular file never blocks; reads go back to the blocking mode (EAGAIN is not an end).
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

bool ReadInputFile(const std::string& path, std::uint64_t maxBytes, std::string& text,
                   std::string& why) {
  const int fd = OpenInputFile(path, maxBytes, why);
  if (fd < 0) return false;
  text.clear();
  char buf[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      why = std::string("cannot read (") + std::strerror(errno) + ")";
      ::close(fd);
      return false;
    }
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > maxBytes) {  // it grew while read
      why = "is more than " + std::to_string(maxBytes) + " bytes (" +
            std::to_string(maxBytes >> 20) + " MB)";
      ::close(fd);
      return false;
    }
    text.append(buf, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return true;
}

}  // namespace msd::render
