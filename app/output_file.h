// An output written whole or not at all, through the one write helper of every output
// (fileformats/atomic_file.h): a temporary beside PATH renamed onto it on Commit(), or in place
// to a device. An empty path means standard output. Off the audio thread only.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>

#include "fileformats/atomic_file.h"

namespace msd {
struct SceneDef;
}

namespace msd::app {

// Registers every file a scene reads (instruments/scene/scene_writer.h SceneInputFiles: the scene,
// its script and tables, its meshes, its sound sources and demo MIDI)
// as an input, so that no output of the command may overwrite one of them.
void RegisterSceneInputs(const SceneDef& def);

// Before any work: refuses (std::runtime_error, RenderError) an output that is, or resolves to,
// a registered input or another of the command's outputs. Empty paths (stdout) are skipped.
void CheckOutputs(std::initializer_list<std::string> outputs);

class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  std::FILE* get() const { return file_; }
  void Commit();  // throws std::runtime_error naming the file on a write error

 private:
  std::string path_;
  std::optional<render::OutputTarget> target_;
  std::FILE* file_ = nullptr;
};

}  // namespace msd::app
