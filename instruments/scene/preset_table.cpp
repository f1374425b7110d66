#include "instruments/scene/preset_table.h"

namespace msd {

namespace {

// presets/NAME/NAME.toml, each with the `description` of its [scene] table.
constexpr PresetInfo kPresets[] = {
    {"additive", "30-mass random chain; speeds of 8 masses drive 16 sines (report §5.1.2)"},
    {"bowed", "an MPE bowed string, 8 copies: a note's bend retunes it, its pressure bows it"},
    {"bell", "a struck 3-D mesh, 8 copies retuned to their notes: inharmonic, bell-like"},
    {"delaunay", "a Delaunay-triangulated drum head at the audio rate, struck by a hammer"},
    {"flock", "80 oriented masses relinked every tick to their visible nearest (report 6.2)"},
    {"granular", "25-mass net; 8 masses are granular read heads (report §5.1.3)"},
    {"keys",
     "16 plucked strings at the audio rate, each retuned to its note, with a sustain pedal"},
    {"membrane", "a 2-D grid at the audio rate, struck by a hammer, heard at one mass"},
    {"mdlstring", "a 40-mass string written as a MIMS .mdl model, struck, heard in stereo"},
    {"scale13", "one 13-D mass; notes force their axis; the scale evolves (report §5.3.2)"},
    {"sine", "one sine per MIDI note; the comparison of fig. 5.7 (bottom)"},
    {"string", "a 1-D string at the audio rate, plucked, heard at one mass (mi.lib's style)"},
};

}  // namespace

std::span<const PresetInfo> BundledPresets() {
  return kPresets;
}

std::string BundledPresetNames() {
  std::string names;
  for (const PresetInfo& p : kPresets) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

}  // namespace msd
