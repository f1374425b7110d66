// Which elements of an edited model a saved scene writes (instruments/scene/scene_writer.h), and
// the number each gets in the saved scene's model. Some elements are made at load by a
// binding, not by a model table: a strike's hammer masses and contact links ([[note]] type =
// "strike", made after the script's masses) and a flock's birds ([[generate]] type = "flock",
// whose table the saved scene keeps, so that they are a flock again). Those are not written
// as [[mass]] or [[link]] (they would come back twice, or as plain masses), and their place
// in the reloaded model is where their binding makes them:
//   masses: the written ones in model order, then the flock's birds, then the hammers;
//   links: the written ones in model order, then the hammers' contact links. A flock's own
//   links are remade at every tick and never saved.
// A binding makes its elements again as they were at load, so an edit to one of them (a
// hammer or a bird deleted or changed, a link to a hammer) cannot be saved: it is refused,
// naming the binding's line. Off the audio thread; throws ScriptError.
#pragma once

#include <vector>

#include "engine/model.h"
#include "instruments/scene/scene.h"

namespace msd {

struct SavedLayout {
  std::vector<int> masses, links;    // model indices written as tables (script lines), in order
  std::vector<int> massNumber;       // model index -> number in the saved scene's model
  std::vector<int> linkNumber;       // model index -> number there; -1 for a flock's link
  int massCount = 0, linkCount = 0;  // of the saved scene's model at load, bindings' included
  int flockLine = 0;  // > 0: the source's flock [[generate]] table (at this line) is kept

  // Every element written, in model order (a scene with no bindings, or an msd script).
  static SavedLayout AllOf(const Model<double>& model);
};

// `edited` the editor's model of the scene `def`; `atLoad` the model `def` built at load.
SavedLayout LayOutSavedScene(const SceneDef& def, const Model<double>& edited,
                             const Model<double>& atLoad);

}  // namespace msd
