// An output written whole or not at all: to PATH.tmp, renamed to PATH on Commit().
// An empty path means standard output. Off the audio thread only.
#pragma once

#include <cstdio>
#include <string>

namespace msd::app {

class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  std::FILE* get() const { return file_; }
  void Commit();  // throws std::runtime_error naming the file on a write error

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

}  // namespace msd::app
