// A live session (`msdsynth play`): an audio stream, MIDI inputs, a scene in the callback,
// and the control loop on the calling thread: terminal commands, preset switches, edits, the
// status line, an optional front end (the window), and the end-of-run summary. Hosts above
// this one (OSC, the plugin's standalone test host) reuse it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "host/audio_engine.h"

namespace msd {
class ScenePlayer;
class Scene;
class CommandGate;  // instruments/edit/command_gate.h
}  // namespace msd

namespace msd::host {

class AudioEngine;
class SnapshotFeed;
struct EngineStatus;

struct LiveOptions {
  std::string preset;
  std::string audioApi = "jack";
  int device = -1;
  std::string midiIn = "all";
  std::string midiApi;  // default: jack with the jack audio API, else alsa
  int buffer = 256;
  int rate = 0;
  std::string record;
  double seconds = 0;
  std::string clientName = "msdsynth";
  bool quiet = false;
  bool demo = false;  // play the scene's [[gesture]] demo (else silent until played)
  std::string tick;   // "external": the model ticks on `bang` only (msd's clock)
  // OSC (docs/osc.md): listen on UDP oscIn (0: no OSC) at oscBind; send the stream and the
  // answers to oscOut (HOST:PORT; empty: answers go back to their sender, no stream).
  int oscIn = 0;
  std::string oscOut;
  int oscEvery = 0;  // a stream bundle every K ticks (0: none)
  std::string oscBind = "127.0.0.1";
};

// What the session needs of a window (app/gui implements it). All on the session's thread.
class LiveFrontEnd {
 public:
  virtual ~LiveFrontEnd() = default;
  // Before `player` goes live (the first, then each preset switch): what to show next.
  // The window's editor prepares its msd messages on `player` (ScenePlayer::PrepareMessage).
  virtual void Describe(ScenePlayer& player, const std::shared_ptr<const Scene>& scene,
                        const std::string& name) = 0;
  // Once the stream runs. Throws std::exception when it cannot open. The front end sends its
  // commands and edits through `gate` (instruments/edit/command_gate.h; main thread): clock
  // settings are checked against the tick budget there.
  virtual void Open(AudioEngine& engine, SnapshotFeed& feed, CommandGate& gate) = 0;
  virtual bool Frame(const EngineStatus& status) = 0;  // false: the window was closed
  virtual void Finish(const EngineStatus& status) = 0;
  virtual std::uint64_t Frames() const = 0;
};

// A live session as an object (issue 25): it owns the stream (the device, or --audio-api none's
// timer), the engine and its players, the recorder, the MIDI inputs and the doors (terminal,
// OSC, window: host/live_doors.h), and its destructor stops the stream and the MIDI inputs
// before anything they call into goes, on every exit.
class LiveSession {
 public:
  // Loads the scene and opens the stream, the OSC socket and the recorder; nothing runs yet.
  // Throws HostError (a device, a socket or a rate it cannot take), ScriptError (the scene).
  LiveSession(const LiveOptions& options, LiveFrontEnd* frontEnd);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;
  // Starts the MIDI inputs, the stream and the window, then polls the doors until Ctrl-C,
  // SIGTERM, `quit`, --seconds, a closed window or a lost stream. Returns the exit status.
  // Throws HostError when the MIDI inputs, the stream or the window cannot start.
  int Run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A LiveSession run: the exit status; a HostError is one line on stderr and status 1.
// `frontEnd` may be null.
int RunLiveSession(const LiveOptions& options, LiveFrontEnd* frontEnd);

}  // namespace msd::host
