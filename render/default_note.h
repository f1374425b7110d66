// The one note `render` plays when there is no MIDI and the scene asks for it
// (SceneDef::defaultNoteSeconds: a .mdl model, docs/mdl.md): note 60, velocity 100, on and,
// a second later, off.
#pragma once

#include <vector>

#include "fileformats/midi_event.h"
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/scene.h"

namespace msd::render {

inline std::vector<TimedMidiEvent> DefaultNote(const SceneDef& def) {
  if (def.defaultNoteSeconds < 0) return {};
  const auto velocity = static_cast<std::uint8_t>(kMdlDefaultNoteVelocity);
  return {{def.defaultNoteSeconds, 0x90, 60, velocity},
          {def.defaultNoteSeconds + 1.0, 0x80, 60, 0}};
}

}  // namespace msd::render
