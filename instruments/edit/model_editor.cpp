#include "instruments/edit/model_editor.h"

#include <cmath>
#include <string>
#include <utility>

#include "engine/msd_program.h"

namespace msd {

namespace {

[[noreturn]] void Refuse(const std::string& field, const std::string& why) {
  throw ScriptError("edit: " + field + ": " + why);
}

// Tangential and normal links carry a vector (§4.4.3); plain and series links do not.
bool Oriented(LinkKind k) {
  return k == LinkKind::kTangential || k == LinkKind::kNormal;
}

bool OnLinks(EditParam p) {
  return p != EditParam::kM;
}

MsdVerb VerbOf(EditParam p) {
  switch (p) {
    case EditParam::kM:
      return MsdVerb::kSetMass;
    case EditParam::kK:
      return MsdVerb::kSetStiffness;
    case EditParam::kD:
      return MsdVerb::kSetDamping;
    case EditParam::kL0:
      return MsdVerb::kSetRestLength;
    case EditParam::kPow:
      return MsdVerb::kSetPower;
    case EditParam::kLmin:
      return MsdVerb::kSetMinLength;
    case EditParam::kLmax:
      break;
  }
  return MsdVerb::kSetMaxLength;
}

double ValueOf(const Model<double>& m, EditParam p, int index) {
  switch (p) {
    case EditParam::kM:
      return m.Mass(index);
    case EditParam::kK:
      return m.Stiffness(index);
    case EditParam::kD:
      return m.Damping(index);
    case EditParam::kL0:
      return m.RestLength(index);
    case EditParam::kPow:
      return m.Power(index);
    case EditParam::kLmin:
      return m.MinLength(index);
    case EditParam::kLmax:
      break;
  }
  return m.MaxLength(index);
}

}  // namespace

ModelEditor::ModelEditor(Model<double> document) : doc_(std::move(document)) {
  for (int i = 0; i < doc_.MassCount(); ++i) massId_.push_back(doc_.MassId(i));
  for (int i = 0; i < doc_.LinkCount(); ++i) linkId_.push_back(doc_.LinkId(i));
  massFormer_.assign(massId_.size(), -1);
  linkFormer_.assign(linkId_.size(), -1);
}

int ModelEditor::MassHandle(int id) {
  for (std::size_t h = 0; h < massId_.size(); ++h)
    if (massId_[h] == id) return static_cast<int>(h);
  Refuse("m", "no mass " + std::to_string(id));
}

int ModelEditor::LinkHandle(int id) {
  for (std::size_t h = 0; h < linkId_.size(); ++h)
    if (linkId_[h] == id) return static_cast<int>(h);
  Refuse("l", "no link " + std::to_string(id));
}

ModelEditor::Action ModelEditor::SetAction(MsdVerb verb, int handle, bool link,
                                           double value) const {
  Action a;
  a.message.verb = verb;
  a.message.value = value;
  a.target = handle;
  a.targetIsLink = link;
  return a;
}

ModelEditor::Messages ModelEditor::Run(const std::vector<Action>& actions) {
  Messages out;
  for (const Action& a : actions) {
    MsdMessage m = a.message;
    if (a.target >= 0) m.target.id = a.targetIsLink ? linkId_[a.target] : massId_[a.target];
    if (a.second >= 0) m.second.id = massId_[a.second];
    if (m.verb == MsdVerb::kDeleteMass) massFormer_[a.target] = massId_[a.target];
    if (m.verb == MsdVerb::kDeleteLink) linkFormer_[a.target] = linkId_[a.target];
    if (m.verb == MsdVerb::kDeleteMass) massId_[a.target] = -1;
    if (m.verb == MsdVerb::kDeleteLink) linkId_[a.target] = -1;
    const bool makesMass = m.verb == MsdVerb::kMass;
    // An element made before gets its creation number back, at its place (undelete).
    if (a.creates >= 0) m.restoreId = makesMass ? massFormer_[a.creates] : linkFormer_[a.creates];
    RunMsdMessage(doc_, m);
    if (a.creates >= 0 && makesMass) {
      massId_[a.creates] = m.restoreId >= 0 ? m.restoreId : doc_.MassId(doc_.MassCount() - 1);
      newMass_ = massId_[a.creates];
    } else if (a.creates >= 0) {
      linkId_[a.creates] = m.restoreId >= 0 ? m.restoreId : doc_.LinkId(doc_.LinkCount() - 1);
    }
    out.push_back(std::move(m));
  }
  return out;
}

ModelEditor::Messages ModelEditor::Record(Step step) {
  Messages out = Run(step.forward);
  done_.push_back(std::move(step));
  undone_.clear();
  return out;
}

ModelEditor::Messages ModelEditor::Undo() {
  if (done_.empty()) return {};
  Step s = std::move(done_.back());
  done_.pop_back();
  Messages out = Run(s.backward);
  undone_.push_back(std::move(s));
  return out;
}

ModelEditor::Messages ModelEditor::Redo() {
  if (undone_.empty()) return {};
  Step s = std::move(undone_.back());
  undone_.pop_back();
  Messages out = Run(s.forward);
  done_.push_back(std::move(s));
  return out;
}

ModelEditor::Messages ModelEditor::AddMass(std::span<const double> position, double mass,
                                           bool mobile) {
  if (!(mass > 0) || !std::isfinite(mass)) Refuse("M", "mass must be > 0");
  if (static_cast<int>(position.size()) != doc_.Dims()) Refuse("x", "one value per axis");
  Action a;
  a.message.verb = MsdVerb::kMass;
  a.message.name = "mass";
  a.message.mobile = mobile;
  a.message.value = mass;
  a.message.vectorSize = doc_.Dims();
  for (int i = 0; i < doc_.Dims(); ++i) {
    if (!std::isfinite(position[i])) Refuse("x", "must be finite");
    a.message.vector[i] = position[i];
  }
  a.creates = static_cast<int>(massId_.size());
  massId_.push_back(-1);
  massFormer_.push_back(-1);
  Step s;
  s.forward.push_back(a);
  Action del;
  del.message.verb = MsdVerb::kDeleteMass;
  del.target = a.creates;
  s.backward.push_back(del);
  return Record(std::move(s));
}

ModelEditor::Messages ModelEditor::AddLink(int mass1, int mass2, const LinkKindChoice& kind,
                                           double stiffness, double damping,
                                           const std::string& table) {
  if (kind.kind == LinkKind::kTable && table.empty())
    Refuse("TABLE", "a table link needs the file of its force table");
  if (mass1 == mass2) Refuse("m2", "a link joins two different masses");
  if (!std::isfinite(stiffness) || !std::isfinite(damping)) Refuse("K", "must be finite");
  const int i1 = doc_.MassIndexOfId(mass1), i2 = doc_.MassIndexOfId(mass2);
  if (i1 < 0 || i2 < 0) Refuse("m1", "no such mass");
  Action a;
  a.message.verb = kind.verb;
  a.message.link.kind = kind.kind;
  a.message.name = "link";
  a.message.link.stiffness = stiffness;
  a.message.link.damping = damping;
  if (kind.kind == LinkKind::kTable) a.message.table = table;
  a.target = MassHandle(mass1);
  a.second = MassHandle(mass2);
  double length2 = 0;
  for (int i = 0; i < doc_.Dims(); ++i) {
    const double d = doc_.Position(i2, i) - doc_.Position(i1, i);
    length2 += d * d;
    a.message.vector[i] = d;
  }
  if (Oriented(kind.kind)) {
    if (!(length2 > 0)) Refuse("v1", "an oriented link needs two masses apart");
    a.message.vectorSize = doc_.Dims();
  }
  a.creates = static_cast<int>(linkId_.size());
  linkId_.push_back(-1);
  linkFormer_.push_back(-1);
  Step s;
  s.forward.push_back(a);
  Messages out = Record(std::move(s));
  // L0 as the document has it, sent to the live model too (its masses may have moved).
  Step& step = done_.back();
  const int l = doc_.LinkCount() - 1;
  Action l0 = SetAction(MsdVerb::kSetRestLength, a.creates, true, doc_.RestLength(l));
  step.forward.push_back(l0);
  Messages more = Run({l0});
  out.insert(out.end(), more.begin(), more.end());
  Action del;
  del.message.verb = MsdVerb::kDeleteLink;
  del.target = a.creates;
  del.targetIsLink = true;
  step.backward.push_back(del);
  return out;
}

void ModelEditor::Recreate(int l, std::vector<Action>& out) {
  Action a;
  const LinkKind kind = doc_.Kind(l);
  if (kind == LinkKind::kTable && doc_.Table(l)->Source().empty())
    Refuse("deleteLink", "a table link whose table has no file cannot be made again (undo)");
  if (kind == LinkKind::kTable) a.message.table = doc_.Table(l)->Source();
  // Plain, series and table links are made by the verb of `link`, told apart by the kind.
  a.message.verb = kind == LinkKind::kTangential ? MsdVerb::kTangentialLink
                   : kind == LinkKind::kNormal   ? MsdVerb::kNormalLink
                                                 : MsdVerb::kLink;
  a.message.link.kind = kind;
  a.message.name = doc_.LinkName(l);
  a.message.link.stiffness = doc_.Stiffness(l);
  a.message.link.damping = doc_.Damping(l);
  a.message.link.power = doc_.Power(l);
  a.message.link.minLength = doc_.MinLength(l);
  a.message.link.maxLength = doc_.MaxLength(l);
  if (Oriented(kind)) {
    a.message.vectorSize = doc_.Dims();
    for (int i = 0; i < doc_.Dims(); ++i) a.message.vector[i] = doc_.Direction(l)[i];
  }
  a.target = MassHandle(doc_.MassId(doc_.LinkMass1(l)));
  a.second = MassHandle(doc_.MassId(doc_.LinkMass2(l)));
  a.creates = LinkHandle(doc_.LinkId(l));
  out.push_back(a);
  out.push_back(SetAction(MsdVerb::kSetRestLength, a.creates, true, doc_.RestLength(l)));
  if (doc_.GroundDamping(l) != 0)
    out.push_back(SetAction(MsdVerb::kSetGroundDamping, a.creates, true, doc_.GroundDamping(l)));
}

ModelEditor::Messages ModelEditor::Delete(const EditSelection& sel) {
  // Every link to go: the selected ones and those on a selected mass, in index order.
  std::vector<int> links, masses;
  for (int l = 0; l < doc_.LinkCount(); ++l) {
    bool go = false;
    for (int id : sel.links) go |= doc_.LinkId(l) == id;
    for (int id : sel.masses)
      go |= doc_.MassId(doc_.LinkMass1(l)) == id || doc_.MassId(doc_.LinkMass2(l)) == id;
    if (go) links.push_back(l);
  }
  for (int m = 0; m < doc_.MassCount(); ++m)
    for (int id : sel.masses)
      if (doc_.MassId(m) == id) masses.push_back(m);
  if (links.empty() && masses.empty()) return {};
  Step s;
  std::vector<Action> relinks;
  for (int l : links) {
    Recreate(l, relinks);
    Action del;
    del.message.verb = MsdVerb::kDeleteLink;
    del.target = LinkHandle(doc_.LinkId(l));
    del.targetIsLink = true;
    s.forward.push_back(del);
  }
  for (int m : masses) {
    Action del;
    del.message.verb = MsdVerb::kDeleteMass;
    del.target = MassHandle(doc_.MassId(m));
    s.forward.push_back(del);
    Action make;
    make.message.verb = MsdVerb::kMass;
    make.message.name = doc_.MassName(m);
    make.message.mobile = doc_.IsMobile(m);
    make.message.value = doc_.Mass(m);
    make.message.vectorSize = doc_.Dims();
    for (int i = 0; i < doc_.Dims(); ++i) make.message.vector[i] = doc_.Position(m, i);
    make.creates = del.target;
    s.backward.push_back(make);
  }
  s.backward.insert(s.backward.end(), relinks.begin(), relinks.end());
  return Record(std::move(s));
}

ModelEditor::Messages ModelEditor::Set(const EditSelection& sel, EditParam p, double v) {
  const bool onLinks = OnLinks(p);
  if (std::isnan(v) || (std::isinf(v) && p != EditParam::kLmax))
    Refuse(kEditParamLabels[static_cast<int>(p)], "must be a finite number");
  if (p == EditParam::kM && !(v > 0)) Refuse("M", "mass must be > 0");
  Step s;
  const std::vector<int>& ids = onLinks ? sel.links : sel.masses;
  for (int id : ids) {
    const int index = onLinks ? doc_.LinkIndexOfId(id) : doc_.MassIndexOfId(id);
    if (index < 0) continue;
    const int h = onLinks ? LinkHandle(id) : MassHandle(id);
    s.forward.push_back(SetAction(VerbOf(p), h, onLinks, v));
    s.backward.push_back(SetAction(VerbOf(p), h, onLinks, ValueOf(doc_, p, index)));
  }
  if (s.forward.empty()) return {};
  return Record(std::move(s));
}

ModelEditor::Messages ModelEditor::SetFixed(const EditSelection& sel, bool fixed) {
  Step s;
  for (int id : sel.masses) {
    const int index = doc_.MassIndexOfId(id);
    if (index < 0 || doc_.IsMobile(index) == !fixed) continue;
    const int h = MassHandle(id);
    s.forward.push_back(SetAction(fixed ? MsdVerb::kSetFixed : MsdVerb::kSetMobile, h, false, 0));
    s.backward.push_back(SetAction(fixed ? MsdVerb::kSetMobile : MsdVerb::kSetFixed, h, false, 0));
  }
  if (s.forward.empty()) return {};
  return Record(std::move(s));
}

}  // namespace msd
