// libFuzzer harness: the TOML scene loader with an msd `script` include. The input is a scene,
// optionally followed by a line "#---" and the text of inc.msd, which the scene may include
// (script = "inc.msd"). A scene that loads is played for a few hundred samples.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string include;
  if (const auto at = text.find("\n#---"); at != std::string::npos) {
    include = text.substr(at + 5);
    text.resize(at + 1);
  }
  fuzz::WriteScratch("inc.msd", include);
  SceneDef def;
  try {
    def = LoadSceneText(text, (fuzz::ScratchDir() / "scene.toml").string());
  } catch (const std::exception&) {
    return 0;
  }
  // Sound sources are fuzzed by fuzz_sound_file; a scene here plays without them.
  for (VoiceDef& v : def.voices) v.source.clear();
  fuzz::RunScene(std::move(def), 512);
  return 0;
}
