// A .mdl model (fileformats/mdl_file.h) as a scene: 1-D, a tick per sample, its labels the
// names of its masses and links, its outputs the microphones, its force inputs played by
// notes and its audioParams by CC 1-8 (docs/mdl.md).
#pragma once

#include <string>
#include <string_view>

#include "fileformats/mdl_file.h"
#include "instruments/scene/scene.h"

namespace msd {

// The force a note gives each frcInput at velocity 127, for one tick.
inline constexpr double kMdlImpulse = 1.0;
// When `render` plays its one note with no MIDI (seconds), and the note's velocity.
inline constexpr double kMdlDefaultNoteSeconds = 0.05;
inline constexpr int kMdlDefaultNoteVelocity = 100;

// Throws ScriptError "FILE:LINE: MODULE: why". `sampleRate` as for LoadSceneText.
SceneDef SceneFromMdlText(std::string_view text, const std::string& path, double sampleRate);
SceneDef SceneFromMdlFile(const std::string& path, double sampleRate = 48000.0);
// The model's masses and links appended to `def` (dims 1), creation numbers following on.
void AppendMdlModel(const mdl::MdlModel& model, SceneDef& def);

}  // namespace msd
