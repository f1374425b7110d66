// Offline rendering: the scene's callback path (ScenePlayer::Process) run block by block
// against a MIDI file, exactly as the live host runs it, into memory. Deterministic:
// the same scene, MIDI, length, rate and block size give the same samples.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fileformats/midi_event.h"
#include "instruments/play/scene_player.h"

namespace msd::render {

struct OfflineRenderOptions {
  double seconds = 10.0;
  double sampleRate = 48000.0;
  int blockFrames = 256;  // the callback's block size
  std::vector<TimedMidiEvent> midi;
  // The scene's [[gesture]] list (its demo); the hosts turn it off when MIDI comes from
  // elsewhere (ScenePlayer::SkipGestures).
  bool gestures = true;
  // Called now and then with the fraction done (for a progress bar).
  std::function<void(double)> progress;
  // Called after every tick, e.g. to trace a mass's speed (fig. 5.4).
  std::function<void(const ScenePlayer&)> tickObserver;
};

struct OfflineRenderResult {
  int channels = 1;
  std::vector<float> interleaved;
  SceneCounters counters;
  std::vector<std::string> warnings;
};

// Throws std::runtime_error (scene or sound-file problems).
OfflineRenderResult RenderOffline(std::shared_ptr<const Scene> scene,
                                  const OfflineRenderOptions& options);
// The same on a player already built at options.sampleRate and blockFrames, from where
// it stands (so a benchmark can leave loading out of the timing).
OfflineRenderResult RenderOffline(ScenePlayer& player, const OfflineRenderOptions& options);

}  // namespace msd::render
