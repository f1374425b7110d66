// Strike and pluck exciters of [[note]] bindings (docs/scenes.md, "Exciters"). A strike
// throws the binding's hammer masses at their targets from the contact distance, at a speed
// set by the velocity; a pluck displaces its masses by an amount set by the velocity and lets
// them go from rest. Audio thread: no allocation.
#pragma once

#include "instruments/play/model_access.h"
#include "instruments/scene/scene.h"

namespace msd {

void Strike(const NoteBinding& b, int velocity, ModelAccess& physics) noexcept;
void Pluck(const NoteBinding& b, int velocity, ModelAccess& physics) noexcept;
// The same with the hammer speed (model units per tick at velocity 127) or the pluck's amount
// given: an [[expression]] on speed or amount (docs/mpe.md).
void Strike(const NoteBinding& b, int velocity, ModelAccess& physics, double speed) noexcept;
void Pluck(const NoteBinding& b, int velocity, ModelAccess& physics, double amount) noexcept;

}  // namespace msd
