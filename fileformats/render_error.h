#pragma once
// The one error type of render/: its message is a single line that names the file.

#include <stdexcept>
#include <string>

namespace msd::render {

class RenderError : public std::runtime_error {
 public:
  // Message is "PATH: WHAT", e.g. "song.mid: truncated track chunk 2 (needs 512 bytes, has 100)".
  RenderError(const std::string& path, const std::string& what);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace msd::render
