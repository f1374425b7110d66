// libFuzzer harness: the msd script parser (engine/msd_message.h through ParseMsdScript), then
// the script as a scene: a ScenePlayer and a few hundred samples of Process().
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "instruments/scene/msd_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  SceneDef def;
  try {
    def.file = "fuzz.msd";
    def.script = ParseMsdScript(text, def.file);
    def.dims = def.script->dims;
    def.name = "fuzz";
  } catch (const std::exception&) {
    return 0;  // refused with an error line: fine
  }
  fuzz::RunScene(std::move(def), 512);
  return 0;
}
