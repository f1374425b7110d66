// The mapping (report ch. 5, fig. 5.1): model attributes to voice parameters, after each tick;
// and the tables the window colours and groups the model by. The only place where physics
// meets sound.
#pragma once

#include <vector>

#include "instruments/play/physics.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/voices.h"
#include "instruments/scene/scene.h"

namespace msd {

// Audio thread: reads each mapping's source, clamps and normalises it to 0..1, shapes it by
// its curve, scales it to the target's range and sets the voice's target. No allocation.
void MapToVoices(const std::vector<MappingDef>& mappings, const Physics& physics, Voices& voices);

// Off the audio thread. Colour keys by creation number (fig. 5.3: red to white along the
// partials a mass feeds; -1 for none), and the link groups by name, as loaded.
std::vector<float> ColourKeys(const SceneDef& def);
std::vector<LinkGroup> LinkGroupsOf(const SceneDef& def);

}  // namespace msd
