// The commands typed at the terminal during `msdsynth play`, one per line:
//   cc N V          a MIDI control change to the scene (N, V in 0..127)
//   tonic NOTE      the tonic of the scale (MIDI note, may be fractional)
//   tickrate HZ     the model's tick rate from the next tick (1 .. 192000)
//   integrator NAME [SUBSTEPS]   msd, centred, symplectic-euler, verlet or rk4 (1..64)
//   note N [V]      note on (velocity V, default 100); `off N` note off
//   grab X [Y [Z]]  grab the model at a point; `move X [Y [Z]]`; `release`
//   bang            one tick now (the only ticks with tick_rate = "external")
//   reset           the model back to its state at load
//   edit MESSAGE    any msd message, e.g. `edit setLMax chain 2`, `edit forceX 25 0.1`
//   preset NAME     switch to another preset or scene file, crossfaded
//   status          print the full status line;  quit | exit   stop
//   help [CMD]      every command with its arguments, or one
#pragma once

#include <cstdint>
#include <string>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd::host {

struct TerminalCommand {
  enum class Kind { kNone, kScene, kNoteOn, kNoteOff, kPreset, kEdit, kStatus, kQuit, kHelp };
  Kind kind = Kind::kNone;  // kNone: an empty line or a comment
  SceneCommand scene;       // kScene
  std::uint8_t note = 0, velocity = 0;
  std::string preset;  // kPreset
  std::string edit;    // kEdit: the msd message, e.g. "setLMax chain 2" (or "restore")
  std::string text;    // kHelp: what to print; else the one-line answer once it is done
};

// Any thread. Throws std::invalid_argument with one line, e.g. "cc: value 300 is not in 0..127".
TerminalCommand ParseTerminalCommand(const std::string& line);

// The banner `play` prints at start: the keys, CCs and commands the scene binds, a line each.
std::string SceneBanner(const SceneDef& def);

}  // namespace msd::host
