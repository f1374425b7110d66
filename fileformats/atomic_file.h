#pragma once
// The one write helper of every output (issue 11). An output goes to an unused temporary name
// beside PATH and is renamed onto PATH only when complete, so a refused or failed command never
// leaves a half-written file at PATH, and never touches a user's own PATH.tmp. An output that
// is not a regular file (a device such as /dev/null, a FIFO, a terminal) is written in place:
// renaming onto it would replace the device with a file. An output that is, or resolves to, one
// of the command's inputs (RegisterInput) is refused before anything is written.
// Control thread only.

#include <string>

namespace msd::render {

// Records path as an input of this process: no OutputTarget may then write to it (or to a
// symlink or hard link of it). Never throws.
void RegisterInput(const std::string& path) noexcept;
// Throws RenderError naming path when it is, or resolves to, a registered input.
void CheckNotAnInput(const std::string& path);

class OutputTarget {
 public:
  // Checks path against the inputs and reserves the temporary file. Throws RenderError.
  explicit OutputTarget(std::string path);
  ~OutputTarget();  // Discard() unless committed
  OutputTarget(const OutputTarget&) = delete;
  OutputTarget& operator=(const OutputTarget&) = delete;
  OutputTarget(OutputTarget&& other) noexcept;
  OutputTarget& operator=(OutputTarget&&) = delete;

  const std::string& path() const { return path_; }
  // The name to open for writing: the temporary file, or path itself when written in place.
  const std::string& writePath() const { return write_; }
  bool inPlace() const { return write_ == path_; }
  // Renames the finished temporary onto path. On failure removes it and throws RenderError.
  void Commit();
  // Removes the temporary file (never the target of an in-place write); never throws.
  void Discard() noexcept;

 private:
  std::string path_, write_;
  bool done_ = false;
};

}  // namespace msd::render
