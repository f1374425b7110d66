// A scene's model written as a .mdl (`msdsynth export SCENE -o OUT.mdl`, docs/mdl.md): the 1-D
// subset the mass-interaction tools read, so that a model made here runs in mi-gen~ and
// mi_faust. What has no .mdl form is refused, naming the element.
#pragma once

#include <string>

#include "instruments/scene/scene.h"

namespace msd {

// The .mdl text of `def`'s model at load. Throws ScriptError "export: ELEMENT: why".
std::string MdlText(const SceneDef& def);

}  // namespace msd
