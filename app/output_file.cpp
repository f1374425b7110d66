#include "app/output_file.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "instruments/scene.h"

namespace msd::app {

void RegisterSceneInputs(const SceneDef& def) {
  render::RegisterInput(def.file);
  if (def.script) render::RegisterInput(def.script->file);
  for (const VoiceDef& v : def.voices) render::RegisterInput(v.source);
  render::RegisterInput(def.demoMidi);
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
