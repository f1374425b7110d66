// An msd message that edits a running model's structure, resolved to index-based
// operations (scene_edit.h) off the audio thread.
#pragma once

#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/scene_edit.h"

namespace msd {

// message: "setLMin l v", "setLMax l v", "setD2 l v", "setPow l v", "setFixed m",
// "setMobile m", "deleteMass m", "deleteLink l", or (an extension: msd has no message for it)
// "setLinkKind l plain" / "setLinkKind l tangential|normal x1 .. xN" (N = dims); l and m are
// creation numbers or names (a name stands for every element that carries it), as in msd
// scripts. Appends the operations
// in the order they must run. Throws ScriptError "edit: FIELD: problem".
template <typename S>
void ResolveMsdEdit(const Model<S>& model, const std::string& message, std::vector<EditOp>& ops);

}  // namespace msd
