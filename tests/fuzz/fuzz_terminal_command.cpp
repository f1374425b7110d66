// libFuzzer harness: the terminal command parser of `msdsynth play` (host/terminal_command.h),
// one line at a time; a parsed scene command is applied to a running scene.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_util.h"
#include "host/terminal_command.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  static ScenePlayer player(LoadScene(fuzz::SinePreset()), 48000, 64);
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<float> out(64 * static_cast<std::size_t>(player.Channels()));
  for (std::string line; std::getline(in, line);) {
    host::TerminalCommand c;
    try {
      c = host::ParseTerminalCommand(line);
    } catch (const std::invalid_argument&) {
      continue;  // one error line: fine
    }
    if (c.kind == host::TerminalCommand::Kind::kScene) {
      player.Apply(c.scene);
      player.Process({}, out, 64);
      fuzz::CheckFinite(out);
    }
  }
  return 0;
}
