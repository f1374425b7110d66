// The URIs the plugin speaks (its own, and those of the LV2 vocabularies it uses), mapped to
// URIDs once at instantiate (urid:map is a required feature).
#pragma once

#include <lv2/atom/atom.h>
#include <lv2/atom/forge.h>
#include <lv2/midi/midi.h>
#include <lv2/patch/patch.h>
#include <lv2/urid/urid.h>

#include <string>

namespace msd::lv2 {

inline constexpr const char* kPluginUri = "https://msdsynth.org/lv2/instrument";
// The same instrument with 16 audio outputs, out_1 .. out_16 (lv2/msdsynth-16.ttl).
inline constexpr const char* kPlugin16Uri = "https://msdsynth.org/lv2/instrument-16";
inline constexpr const char* kSceneUri = "https://msdsynth.org/lv2/instrument#scene";
inline constexpr const char* kEditUri = "https://msdsynth.org/lv2/instrument#edit";
// State keys beside #scene: the edits since load (one atom:String, one message a line, in
// order) and each macro that was set (#macro1 .. #macro8, atom:Float).
inline constexpr const char* kEditsUri = "https://msdsynth.org/lv2/instrument#edits";
inline constexpr const char* kMacroUriStem = "https://msdsynth.org/lv2/instrument#macro";

struct Uris {
  LV2_URID atomPath, atomString, atomFloat, atomVector, atomSequence, atomObject, atomUrid;
  LV2_URID midiEvent, patchSet, patchGet, patchProperty, patchValue;
  LV2_URID scene, edit, edits;
  LV2_URID macro[8];  // #macro1 .. #macro8, the state's macro values

  void Map(LV2_URID_Map* map) {
    auto m = [map](const char* uri) { return map->map(map->handle, uri); };
    atomPath = m(LV2_ATOM__Path);
    atomString = m(LV2_ATOM__String);
    atomFloat = m(LV2_ATOM__Float);
    atomVector = m(LV2_ATOM__Vector);
    atomSequence = m(LV2_ATOM__Sequence);
    atomObject = m(LV2_ATOM__Object);
    atomUrid = m(LV2_ATOM__URID);
    midiEvent = m(LV2_MIDI__MidiEvent);
    patchSet = m(LV2_PATCH__Set);
    patchGet = m(LV2_PATCH__Get);
    patchProperty = m(LV2_PATCH__property);
    patchValue = m(LV2_PATCH__value);
    scene = m(kSceneUri);
    edit = m(kEditUri);
    edits = m(kEditsUri);
    for (int k = 0; k < 8; ++k)
      macro[k] = m((std::string(kMacroUriStem) + std::to_string(k + 1)).c_str());
  }
};

}  // namespace msd::lv2
