// Saving an edited scene (the editor, docs/editor.md): the scene's model replaced by an
// edited one, everything else kept. An msd script is written as masses and links with every
// parameter (setL, setD2, walls where they differ from msd's defaults) and keeps the original
// file's scheduled `at` lines; a TOML scene keeps its text but for the model's tables
// ([[mass]], [[generate]], [[link]], [walls] and [model].script), which are written from the
// model. Masses and links are numbered 0, 1, 2... in model order, so the saved file reloads
// to the same model (BuildSceneModel of the reloaded scene equals `model`).
#pragma once

#include <string>

#include "engine/model.h"
#include "instruments/scene.h"

namespace msd {

// The script text of `model`, then `scheduledLines` (the source's `at` lines) verbatim.
std::string MsdScriptText(const Model<double>& model, const std::string& scheduledLines);
// `sourceText` (a TOML scene; may be empty) with its model replaced by `model`. Throws
// ScriptError for a table link (its table file is not known here).
std::string TomlSceneText(const std::string& sourceText, const Model<double>& model);
// Writes `model` as the scene `def` came from, to `path`: .msd as a script, .toml as a TOML
// scene (keeping the source's voices, mappings, bindings and gestures when it was TOML).
// Written whole or not at all. Throws std::runtime_error naming path.
void SaveEditedScene(const SceneDef& def, const Model<double>& model, const std::string& path);

}  // namespace msd
