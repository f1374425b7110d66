#include "instruments/scene/saved_layout.h"

#include <string>

#include "engine/msd_message.h"

namespace msd {

namespace {

using M = Model<double>;

bool SameMass(const M& a, int i, const M& b, int j) {
  if (a.Mass(i) != b.Mass(j) || a.IsMobile(i) != b.IsMobile(j)) return false;
  for (int k = 0; k < a.Dims(); ++k)
    if (a.Position(i, k) != b.Position(j, k) || a.Speed(i, k) != b.Speed(j, k)) return false;
  return true;
}

bool SameLink(const M& a, int i, const M& b, int j) {
  return a.Kind(i) == b.Kind(j) && a.MassId(a.LinkMass1(i)) == b.MassId(b.LinkMass1(j)) &&
         a.MassId(a.LinkMass2(i)) == b.MassId(b.LinkMass2(j)) && a.Stiffness(i) == b.Stiffness(j) &&
         a.Damping(i) == b.Damping(j) && a.RestLength(i) == b.RestLength(j) &&
         a.Power(i) == b.Power(j) && a.MinLength(i) == b.MinLength(j) &&
         a.MaxLength(i) == b.MaxLength(j) && a.GroundDamping(i) == b.GroundDamping(j);
}

[[noreturn]] void Refuse(const SceneDef& def, int line, const std::string& what) {
  throw ScriptError(def.file + ":" + std::to_string(line) + ": " + what +
                    "; it is made again from this table at load: undo that edit to save");
}

}  // namespace

SavedLayout SavedLayout::AllOf(const M& model) {
  SavedLayout s;
  for (int i = 0; i < model.MassCount(); ++i) {
    s.masses.push_back(i);
    s.massNumber.push_back(i);
  }
  for (int l = 0; l < model.LinkCount(); ++l) {
    const bool flock = model.IsFlockLink(l);
    if (!flock) s.links.push_back(l);
    s.linkNumber.push_back(flock ? -1 : l);
  }
  s.massCount = model.MassCount();
  s.linkCount = static_cast<int>(s.links.size());
  return s;
}

SavedLayout LayOutSavedScene(const SceneDef& def, const M& edited, const M& atLoad) {
  // The bindings' elements, in the order they make them, as edited-model indices.
  std::vector<int> hammers, contacts, birds;
  const int firstContact =
      atLoad.LinkCount() - atLoad.FlockLinkCount() - static_cast<int>(def.hammerLinks.size());
  int k = 0;
  for (size_t n = 0; n < def.notes.size(); ++n) {
    const NoteBinding& b = def.notes[n];
    const std::string where = "note[" + std::to_string(n) + "]";
    for (int id : b.hammers) {
      const int h = edited.MassIndexOfId(id), at = atLoad.MassIndexOfId(id);
      const int contactAt = firstContact + k++;
      const int c = edited.LinkIndexOfId(atLoad.LinkId(contactAt));
      if (h < 0 || c < 0)
        Refuse(def, b.line,
               where + ": the edits deleted its hammer (mass " + std::to_string(id) +
                   ") or the hammer's contact link");
      if (!SameMass(edited, h, atLoad, at) || !SameLink(edited, c, atLoad, contactAt))
        Refuse(
            def, b.line,
            where + ": the edits changed its hammer (mass " + std::to_string(id) + ") or its link");
      hammers.push_back(h);
      contacts.push_back(c);
    }
  }
  if (def.flock) {
    const FlockSceneDef& f = *def.flock;
    if (def.script && !def.script->scheduled.empty())
      Refuse(def, f.line,
             "generate (flock): a scene with a flock and a scheduled script cannot be saved");
    for (int id : f.birds) {
      const int i = edited.MassIndexOfId(id);
      if (i < 0 || !SameMass(edited, i, atLoad, atLoad.MassIndexOfId(id)))
        Refuse(def, f.line,
               "generate (flock): the edits deleted or changed bird " + std::to_string(id));
      birds.push_back(i);
    }
  }

  SavedLayout s;
  s.flockLine = def.flock ? def.flock->line : 0;
  std::vector<char> made(static_cast<size_t>(edited.MassCount()), 0);
  for (int i : hammers) made[static_cast<size_t>(i)] = 1;
  for (int i : birds) made[static_cast<size_t>(i)] = 2;
  s.massNumber.assign(made.size(), -1);
  for (int i = 0; i < edited.MassCount(); ++i)
    if (!made[static_cast<size_t>(i)]) {
      s.massNumber[static_cast<size_t>(i)] = static_cast<int>(s.masses.size());
      s.masses.push_back(i);
    }
  int next = static_cast<int>(s.masses.size());
  for (int i : birds) s.massNumber[static_cast<size_t>(i)] = next++;
  for (int i : hammers) s.massNumber[static_cast<size_t>(i)] = next++;
  s.massCount = next;

  std::vector<char> contact(static_cast<size_t>(edited.LinkCount()), 0);
  for (int l : contacts) contact[static_cast<size_t>(l)] = 1;
  s.linkNumber.assign(contact.size(), -1);
  for (int l = 0; l < edited.LinkCount(); ++l) {
    if (contact[static_cast<size_t>(l)] || edited.IsFlockLink(l)) continue;
    // A [[link]] is read before the [[note]] tables that make the hammers.
    for (int end : {edited.LinkMass1(l), edited.LinkMass2(l)})
      if (made[static_cast<size_t>(end)] == 1)
        throw ScriptError(def.file + ": save: link " + std::to_string(edited.LinkId(l)) +
                          " joins a strike's hammer (mass " + std::to_string(edited.MassId(end)) +
                          "), which is made after the model's links: delete that link to save");
    s.linkNumber[static_cast<size_t>(l)] = static_cast<int>(s.links.size());
    s.links.push_back(l);
  }
  next = static_cast<int>(s.links.size());
  for (int l : contacts) s.linkNumber[static_cast<size_t>(l)] = next++;
  s.linkCount = next;
  return s;
}

}  // namespace msd
