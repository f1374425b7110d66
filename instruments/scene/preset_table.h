#pragma once
// The bundled presets: one table that `msdsynth presets`, every --help, the unknown-preset
// error and the README's list come from. tests/cli/test_new_user.cpp holds it to presets/: one
// row a folder, each description the file's own.
#include <span>
#include <string>

namespace msd {

struct PresetInfo {
  const char* name;
  const char* description;  // the preset file's `description`, one line
};

std::span<const PresetInfo> BundledPresets();

// "additive, bell, ..., string": the names, in the table's order.
std::string BundledPresetNames();

}  // namespace msd
