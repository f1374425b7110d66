// Rendering the bundled instruments for tests: presets loaded from the source tree, rendered
// through RenderOffline (the live callback path) at a fixed rate, mixed to mono, analysed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fileformats/midi_event.h"
#include "fileformats/spectrogram.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd::test {

constexpr double kRate = 48000.0;

// MSD_SOURCE_DIR/relative.
std::string SourcePath(const std::string& relative);
// presets/NAME/NAME.toml from the source tree, as a definition the test may change.
SceneDef LoadPresetDef(const std::string& name);
// The preset's bundled demo MIDI file, or none.
std::vector<render::TimedMidiEvent> DemoMidi(const SceneDef& def);

struct RenderSpec {
  double seconds = 8.0;
  int blockFrames = 256;
  std::vector<render::TimedMidiEvent> midi;
  std::function<void(const ScenePlayer&)> tickObserver;
};

// Renders at kRate and returns the mono mix (the average of the channels).
std::vector<float> RenderMono(const SceneDef& def, const RenderSpec& spec);

// An STFT of a render (docs/spectrogram.md), N and hop in samples at kRate.
render::Spectrogram Analyse(const std::vector<float>& mono, int fftSize, int hop);

// The frame nearest to a time.
int FrameAt(const render::Spectrogram& s, double seconds);
// Mean and max of a per-frame measure over the frames in [t0, t1].
double MeanOver(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
                double t1);
double MaxOver(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
               double t1);
// The first frame at or after t0 where perFrame reaches threshold; -1 if none.
int FirstFrameAbove(const render::Spectrogram& s, const std::vector<double>& perFrame, double t0,
                    double threshold);

// The largest |x[i] - x[i - 1]| for i in [max(from, 1), to): a click or a step in a signal.
double LargestStep(const std::vector<double>& x, std::size_t from, std::size_t to);

}  // namespace msd::test
