// The calls a note makes on one copy of the scene's model: the exciters
// (instruments/play/exciters.h), retuning (instruments/play/retune.h) and the mics
// (instruments/play/listen.h). A Physics is one; so is a lane of the copies laid out wide
// (instruments/play/wide_physics.h). Masses and links by creation number. Audio thread: nothing
// here allocates, locks or throws.
#pragma once

#include "instruments/scene/scene.h"

namespace msd {

class ModelAccess {
 public:
  virtual ~ModelAccess() = default;
  virtual int Dims() const = 0;
  // what: 0 position, 1 speed (model units per tick), 2 force of the last tick.
  virtual double MassValue(int massId, int axis, int what) const = 0;
  // The same, `index` a hint of the mass's index kept by the caller (any value at first;
  // looked up again only when edits moved the mass). For per-sample readers (mics).
  virtual double MassValueAt(int& index, int massId, int axis, int what) const = 0;
  virtual void AddForce(int massId, int axis, double f) = 0;
  // Moves a mass (its speed zeroed, as msd's setPos) or sets its speed, model units per tick.
  virtual void SetPosition(int massId, int axis, double x) = 0;
  virtual void SetSpeed(int massId, int axis, double v) = 0;
  virtual void SetLinkParam(CcParam param, int linkId, double value) = 0;
};

}  // namespace msd
