// `msdsynth presets`: the bundled presets, each with its one-line description
// (instruments/scene/preset_table.h, the one list every help text and error names).
#include <cstdio>
#include <string>

#include "app/commands.h"
#include "instruments/scene/preset_table.h"

namespace msd::app {

namespace {

int Presets() {
  for (const PresetInfo& p : BundledPresets()) std::printf("%-10s %s\n", p.name, p.description);
  return 0;
}

}  // namespace

std::string PresetHelp(const std::string& what) {
  return "Bundled preset (" + BundledPresetNames() + ") or " + what;
}

Runner AddPresetsCommand(CLI::App& app) {
  app.add_subcommand("presets", "List the bundled presets, each with its description");
  return [] { return Presets(); };
}

}  // namespace msd::app
