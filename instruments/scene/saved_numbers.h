// How the masses and links of an edited model are numbered in the file it is saved to
// (instruments/scene/scene_writer.h): 0, 1, 2... in the saved order
// (instruments/scene/saved_layout.h: the model's, but for the elements a binding makes at load).
// Everything else a scene keeps names them by their creation numbers at load, which deletions leave
// with gaps: the scheduled `at` lines of its script and the mass and link keys of [[map]],
// [[note]],
// [[listen]], [[gesture]] and [osc]/[[osc]]. These are renumbered here, so that they name the
// same elements in the saved file; one that names a deleted element is refused, with where
// it is written. Off the audio thread; throws ScriptError.
#pragma once

#include <string>

#include "engine/model.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/saved_layout.h"

namespace msd {

class SavedNumbers {
 public:
  // `model` is the edited model, `layout` its saved order; `massesAtLoad` and `linksAtLoad`
  // the creation numbers the scene's model had given at load (Model::NextMassId, NextLinkId):
  // the schedule's own creations come after them, and after the saved elements once saved.
  SavedNumbers(const Model<double>& model, const SavedLayout& layout, int massesAtLoad,
               int linksAtLoad);
  // The number in the saved file of mass (link) creation number `id`; throws ScriptError
  // "WHERE: mass ID was deleted ..." for an element the edits deleted.
  int Mass(int id, const std::string& where) const;
  int Link(int id, const std::string& where) const;

  // The script's scheduled messages as `at TICK MESSAGE` lines, renumbered; a force table's
  // file named relative to `directory` (where the lines are saved).
  std::string ScheduledLines(const MsdScript& script, const std::string& directory) const;
  // `text` (a TOML scene read from `file`) with the creation numbers of its references
  // renumbered in place; names, comments and layout kept.
  std::string TomlReferences(const std::string& text, const std::string& file) const;

 private:
  const Model<double>& model_;
  const SavedLayout& layout_;
  int massesAtLoad_, linksAtLoad_;
};

// `path` (as the program opens it) named from `directory`: relative when both are, so a
// saved file and the table beside it move together.
std::string PathFrom(const std::string& directory, const std::string& path);

}  // namespace msd
