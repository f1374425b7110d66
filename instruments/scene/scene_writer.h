// Saving an edited scene (the editor, docs/editor.md): the scene's model replaced by an
// edited one, everything else kept. An msd script is written as masses and links with every
// parameter (setL, setD2, walls where they differ from msd's defaults) and keeps the original
// file's scheduled `at` lines; a TOML scene keeps its text but for the model's tables
// ([[mass]], [[generate]], [[link]], [walls] and [model].script), which are written from the
// model. Masses and links are numbered 0, 1, 2... in model order, so the saved file reloads
// to the same model (BuildSceneModel of the reloaded scene equals `model`).
#pragma once

#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/scene/scene.h"

namespace msd {

// The script text of `model`, then `scheduledLines` (`at` lines) verbatim; table links name
// their files from `directory` (where the script is saved).
std::string MsdScriptText(const Model<double>& model, const std::string& scheduledLines,
                          const std::string& directory = {});
// `sourceText` (a TOML scene; may be empty) with its model replaced by `model`; table links
// name their files from `directory`. With a `script`, the model is in that script (the scene
// includes it as `[model] script` and has no model tables of its own).
std::string TomlSceneText(const std::string& sourceText, const Model<double>& model,
                          const std::string& directory = {}, const std::string& script = {});
// Where a TOML scene saved at `tomlPath` whose included script had scheduled lines keeps its
// model and those lines: PATH.model.msd beside it (`net.toml` -> `net.model.msd`).
std::string ModelScriptFor(const std::string& tomlPath);
// Writes `model` as the scene `def` came from, to `path`: .msd as a script, .toml as a TOML
// scene (keeping the source's voices, mappings, bindings and gestures when it was TOML; with
// its included script's scheduled lines, the model and the lines in ModelScriptFor(path)). Every
// reference to a mass or link by creation number (the scheduled lines; [[map]], [[note]],
// [[listen]], [[gesture]], [osc]) is renumbered for the saved order
// (instruments/scene/saved_numbers.h); one that names a deleted element is refused. Written whole
// or not at all. Throws std::runtime_error (or ScriptError) naming the file. Never replaces a
// device, a FIFO, a directory or a file the scene reads (its sources, tables, meshes, MIDI); the
// scene's own file and its included script only with `saveOver`
// (`play --save-over`), else refused naming the flag.
void SaveEditedScene(const SceneDef& def, const Model<double>& model, const std::string& path,
                     bool saveOver = false);

// Every file loading `def` read: the scene, its script and the table files its lines name,
// its links' force tables, its mesh files, its voices' sources and its demo MIDI.
std::vector<std::string> SceneInputFiles(const SceneDef& def);

// Whether two paths name one file: the same file on disk, or (not both there yet) the same
// name once made absolute and normal.
bool SameFile(const std::string& a, const std::string& b);

}  // namespace msd
