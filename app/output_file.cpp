#include "app/output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "instruments/scene/scene.h"
#include "instruments/scene/scene_writer.h"

namespace msd::app {

void RegisterSceneInputs(const SceneDef& def) {
  for (const std::string& file : SceneInputFiles(def)) render::RegisterInput(file);
}

void CheckOutputs(std::initializer_list<std::string> outputs) {
  std::vector<std::string> seen;
  for (const std::string& path : outputs) {
    if (path.empty()) continue;
    render::CheckNotAnInput(path);
    for (const std::string& other : seen)
      if (SameFile(path, other))
        throw std::runtime_error(path + ": is written twice by this command (also as " + other +
                                 "); give each output its own file");
    seen.push_back(path);
  }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) {
    file_ = stdout;
    return;
  }
  target_.emplace(path_);
  file_ = std::fopen(target_->writePath().c_str(), "wb");
  if (!file_) throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (file_ && file_ != stdout) std::fclose(file_);
  // target_ removes the temporary unless committed
}

void OutputFile::Commit() {
  if (file_ == stdout) {
    if (std::fflush(stdout) != 0) throw std::runtime_error("standard output: write failed");
    return;
  }
  const bool ok = std::ferror(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw std::runtime_error(path_ + ": write failed");
  target_->Commit();
}

}  // namespace msd::app
