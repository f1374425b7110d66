// An OSC message as a request of the live session: the one more parser in front of the msd
// message language (engine/msd_message.h). `/msd/<verb>` arguments become MsdArgs for
// ParseMsdMessage; the player's controls (/note /cc /tonic /tickrate /integrator /preset)
// become SceneCommands or notes. No liblo here: the server converts lo_args to OscArgs.
// Control thread only; throws OscError with one line.
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/msd_message.h"
#include "instruments/play/scene_player.h"

namespace msd::host {

class OscError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One OSC argument: its type tag, and its value as a number (i h f d) or text (s S).
struct OscArg {
  char type = 'i';
  double number = 0;
  std::string_view text;
};

struct OscRequest {
  enum class Kind : std::uint8_t {
    kMsd,     // an msd message for the model: PrepareMessage, then post the edit
    kScene,   // a SceneCommand (bang, cc, tonic, tickrate, integrator)
    kNote,    // note-on (velocity > 0) or note-off
    kPreset,  // switch presets
    kGet,     // a query (get, massesPosL..., infosL) answered on the stream's sender
  };
  Kind kind = Kind::kMsd;
  MsdMessage msd;  // kMsd, and kGet (verb kGet, kList or kInfos)
  SceneCommand scene;
  int note = 0, velocity = 0;
  std::string preset;
};

// Parses `path` with its arguments for a model of `dims` dimensions. Throws OscError
// "ADDRESS: problem" for an unknown address, a wrong type tag, a NaN or out-of-range number,
// or what ParseMsdMessage refuses.
OscRequest ParseOscRequest(std::string_view path, std::span<const OscArg> args, int dims);

}  // namespace msd::host
