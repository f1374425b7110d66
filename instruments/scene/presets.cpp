// Where bundled presets are found, and turning a name or path into a Scene.
#include <unistd.h>
#include <cstdlib>
#include <filesystem>

#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/preset_table.h"
#include "instruments/scene/scene.h"

#ifndef MSD_PRESET_DIR
#define MSD_PRESET_DIR ""
#endif

namespace msd {

namespace fs = std::filesystem;

std::string FindPreset(const std::string& name) {
  // $MSD_PRESETS, then presets/ beside the program's build folder, then the source tree.
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("MSD_PRESETS")) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path() / "presets");
    dirs.push_back(exe.parent_path().parent_path() / "presets");
  }
  dirs.emplace_back(MSD_PRESET_DIR);
  for (const auto& d : dirs) {
    const fs::path p = d / name / (name + ".toml");
    if (!d.empty() && fs::exists(p, ec)) return p.string();
  }
  return "";
}

SceneDef EmptyScene(int dims) {
  if (dims < 1 || dims > kMaxDims)
    throw ScriptError("new: dims: must be from 1 to " + std::to_string(kMaxDims));
  SceneDef def;
  def.dims = dims;
  def.name = "new " + std::to_string(dims) + "-D scene";
  MsdScript script;
  script.dims = dims;
  def.script = std::move(script);
  return def;
}

std::shared_ptr<const Scene> LoadScene(const std::string& presetOrPath) {
  if (presetOrPath == "new:1" || presetOrPath == "new:2" || presetOrPath == "new:3")
    return std::make_shared<Scene>(EmptyScene(presetOrPath.back() - '0'));
  const fs::path p(presetOrPath);
  if (p.extension() == ".msd") return std::make_shared<Scene>(SceneFromMsdScript(presetOrPath));
  if (p.extension() == ".mdl") return std::make_shared<Scene>(SceneFromMdlFile(presetOrPath));
  if (p.extension() == ".toml") return std::make_shared<Scene>(LoadSceneFile(presetOrPath));
  const std::string found = FindPreset(presetOrPath);
  if (found.empty())
    throw ScriptError(presetOrPath +
                      ": no bundled preset of that name and no .toml or .msd file (presets: " +
                      BundledPresetNames() + "; `msdsynth presets` describes them)");
  return std::make_shared<Scene>(LoadSceneFile(found));
}

std::shared_ptr<const Scene> SceneAtRate(std::shared_ptr<const Scene> scene, double sampleRate) {
  const SceneDef& d = scene->Def();
  if (!d.clock.Audio() || d.clock.hz == sampleRate) return scene;
  // Hz and seconds convert for the rate at load (engine/tuning.h): the file is read again.
  if (fs::path(d.file).extension() == ".mdl")
    return std::make_shared<Scene>(SceneFromMdlText(d.sourceText, d.file, sampleRate));
  return std::make_shared<Scene>(d.sourceText.empty()
                                     ? LoadSceneFile(d.file, sampleRate)
                                     : LoadSceneText(d.sourceText, d.file, sampleRate));
}

std::vector<std::shared_ptr<const synth::SoundBuffer>> Scene::LoadSounds(double sampleRate) const {
  std::vector<std::shared_ptr<const synth::SoundBuffer>> out;
  for (const VoiceDef& v : def_.voices) {
    if (v.kind != VoiceKind::kGranular) {
      out.push_back(nullptr);
      continue;
    }
    out.push_back(std::make_shared<synth::SoundBuffer>(
        synth::LoadSoundFile(v.source, static_cast<float>(sampleRate))));
  }
  return out;
}

}  // namespace msd
