#include "engine/msd_program.h"

#include <algorithm>
#include <cmath>

#include "engine/limits.h"

namespace msd {

namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw ScriptError(field + ": " + what);
}

template <typename S>
bool AnyCarries(const Model<S>& model, std::uint32_t nameId, bool links) {
  const int n = links ? model.LinkCount() : model.MassCount();
  for (int i = 0; i < n; ++i)
    if ((links ? model.Directory().LinkNameId(i) : model.Directory().MassNameId(i)) == nameId)
      return true;
  return false;
}

// A reference to masses (links) that exist now in `model`.
template <typename S>
MsdTarget Resolve(const Model<S>& model, const MsdRef& ref, bool links, const char* field) {
  const char* what = links ? "link" : "mass";
  MsdTarget t;
  if (ref.id >= 0) {
    const int index =
        links ? model.Directory().LinkIndexOfId(ref.id) : model.Directory().MassIndexOfId(ref.id);
    if (index < 0)
      Fail(field, std::string("no ") + what + " has creation number " + std::to_string(ref.id));
    t.kind = MsdTarget::Kind::kId;
    t.id = ref.id;
    return t;
  }
  t.nameId = model.Directory().FindName(ref.name);
  if (t.nameId == NameTable::kNone || !AnyCarries(model, t.nameId, links))
    Fail(field, std::string("no ") + what + " is named '" + ref.name + "'");
  t.kind = MsdTarget::Kind::kName;
  return t;
}

// Calls fn(index) for each element the target names now; false when there is none.
// Descending order lets fn delete the element it is given.
// A flock's links (engine/flock.h) are remade at every tick: an edit would last one tick, so
// only `get` reaches them (withFlock); to any other op they do not exist (kMissing).
template <typename S, typename F>
bool ForEach(const Model<S>& model, const MsdTarget& t, bool links, bool descending, F&& fn,
             bool withFlock = false) {
  const int n = links && !withFlock ? model.LinkCount() - model.FlockLinkCount()
                : links             ? model.LinkCount()
                                    : model.MassCount();
  auto indexOf = [&](int id) {
    const int i = links ? model.Directory().LinkIndexOfId(id) : model.Directory().MassIndexOfId(id);
    return i < n ? i : -1;
  };
  switch (t.kind) {
    case MsdTarget::Kind::kId: {
      const int i = indexOf(t.id);
      if (i < 0) return false;
      fn(i);
      return true;
    }
    case MsdTarget::Kind::kRange: {
      // Clamped to the numbers given so far, and walked by whichever is shorter: the range's
      // numbers or the model's elements (a range to 2^31 - 1 costs at most n steps, and its
      // counter never passes INT_MAX).
      const int next = links ? model.Directory().NextLinkId() : model.Directory().NextMassId();
      const int first = std::max(t.id, 0), last = std::min(t.last, next - 1);
      bool any = false;
      if (first > last) return false;
      if (static_cast<long long>(last) - first < n) {
        for (int id = first; id <= last; ++id)
          if (const int i = indexOf(id); i >= 0) fn(i), any = true;
      } else {
        for (int i = 0; i < n; ++i) {
          const int id = links ? model.Links().Id(i) : model.Masses().Id(i);
          if (id >= first && id <= last) fn(i), any = true;
        }
      }
      return any;
    }
    case MsdTarget::Kind::kAll:
      for (int k = 0; k < n; ++k) fn(descending ? n - 1 - k : k);
      return n > 0;
    case MsdTarget::Kind::kName: {
      bool any = false;
      for (int k = 0; k < n; ++k) {
        const int i = descending ? n - 1 - k : k;
        if ((links ? model.Directory().LinkNameId(i) : model.Directory().MassNameId(i)) == t.nameId)
          fn(i), any = true;
      }
      return any;
    }
  }
  return false;
}

// The name a creating op gives its element: interned here, and listed for other copies.
template <typename S>
void ResolveNewName(Model<S>& model, const std::string& name, MsdOp& op, MsdProgram& program) {
  const std::uint32_t before = model.Directory().NameCount();
  op.nameId = model.Directory().InternName(name);
  if (op.nameId >= before) {
    op.newName = static_cast<std::int32_t>(program.names.size());
    program.names.push_back(name);
  }
}

// A table link's force table: the model's when it holds one from that file, else read now
// (ForceTable::Load) and listed for the other copies.
template <typename S>
void ResolveTable(Model<S>& model, const std::string& file, MsdOp& op, MsdProgram& program) {
  op.tableId = model.Directory().FindTable(file);
  if (op.tableId != TableList::kNone) return;
  std::shared_ptr<const ForceTable> table;
  try {
    table = std::make_shared<const ForceTable>(ForceTable::Load(file));
  } catch (const std::exception& e) {
    Fail("TABLE", e.what());
  }
  op.tableId = model.Directory().InternTable(table);
  op.newTable = static_cast<std::int32_t>(program.tables.size());
  program.tables.push_back(std::move(table));
}

// undelete: the number was given once and its element is gone.
template <typename S>
void CheckRestore(const Model<S>& model, const MsdMessage& m) {
  const bool link = m.verb != MsdVerb::kMass;
  const int next = link ? model.Directory().NextLinkId() : model.Directory().NextMassId();
  const char* what = link ? "link" : "mass";
  if (m.restoreId >= next)
    Fail("ID", std::string("no ") + what + " was ever given creation number " +
                   std::to_string(m.restoreId));
  if ((link ? model.Directory().LinkIndexOfId(m.restoreId)
            : model.Directory().MassIndexOfId(m.restoreId)) >= 0)
    Fail("ID", std::string("the ") + what + " with creation number " + std::to_string(m.restoreId) +
                   " exists");
}

template <typename S>
bool SetLinkValue(Model<S>& model, MsdVerb verb, int l, double value) {
  const S x = static_cast<S>(value);
  switch (verb) {
    case MsdVerb::kSetStiffness:
      model.SetStiffness(l, x);
      break;
    case MsdVerb::kSetDamping:
      model.SetDamping(l, x);
      break;
    case MsdVerb::kSetGroundDamping:
      model.SetGroundDamping(l, x);
      break;
    case MsdVerb::kSetRestLength:
      model.SetRestLength(l, x);
      break;
    case MsdVerb::kSetMinLength:
      model.SetMinLength(l, x);
      break;
    case MsdVerb::kSetMaxLength:
      model.SetMaxLength(l, x);
      break;
    case MsdVerb::kSetPower:
      model.SetPower(l, x);
      break;
    default:
      return false;
  }
  return true;
}

// The values one element answers with for `op`'s selector, into v (kMsdEchoValues room):
// a link's length, a link's two masses' positions (linksPos), a mass's N values; kInfo gives
// msd's creation echo (Mass: MOBILE M x1..xN; Link: M1 M2 K D [v1..vN] [P [Lmin [Lmax]]]).
template <typename S>
int Values(const Model<S>& model, const MsdOp& op, int i, double* v) {
  const int dims = model.Dims();
  if (op.form == MsdGetForm::kInfo && op.selector == MsdSelector::kLinksPos) {
    int n = 0;
    v[n++] = model.Masses().Id(model.Links().Mass1(i));
    v[n++] = model.Masses().Id(model.Links().Mass2(i));
    v[n++] = static_cast<double>(model.Links().Stiffness(i));
    v[n++] = static_cast<double>(model.Links().Damping(i));
    const LinkKind kind = model.Links().Kind(i);
    if (kind == LinkKind::kTangential || kind == LinkKind::kNormal)
      for (int a = 0; a < dims; ++a) v[n++] = static_cast<double>(model.Links().Direction(i)[a]);
    // msd's tail: as much of P Lmin Lmax as differs from the defaults (1, 0, no maximum).
    const double p = model.Links().Power(i), lo = model.Links().MinLength(i),
                 hi = model.Links().MaxLength(i);
    const int tail = std::isfinite(hi) ? 3 : lo != 0 ? 2 : p != 1 ? 1 : 0;
    const double t[] = {p, lo, hi};
    for (int k = 0; k < tail; ++k) v[n++] = t[k];
    return n;
  }
  if (op.form == MsdGetForm::kInfo) {
    v[0] = model.Masses().IsMobile(i) ? 1 : 0;
    v[1] = static_cast<double>(model.Masses().Mass(i));
    for (int a = 0; a < dims; ++a) v[2 + a] = static_cast<double>(model.Masses().Position(i, a));
    return dims + 2;
  }
  if (op.selector == MsdSelector::kLinksLengths) {
    v[0] = static_cast<double>(model.Links().Length(i));
    return 1;
  }
  if (op.selector == MsdSelector::kLinksPos) {
    for (int a = 0; a < dims; ++a) {
      v[a] = static_cast<double>(model.Masses().Position(model.Links().Mass1(i), a));
      v[dims + a] = static_cast<double>(model.Masses().Position(model.Links().Mass2(i), a));
    }
    return 2 * dims;
  }
  for (int a = 0; a < dims; ++a)
    v[a] = static_cast<double>(
        op.selector == MsdSelector::kMassesPos      ? model.Masses().Position(i, a)
        : op.selector == MsdSelector::kMassesSpeeds ? model.Masses().Speed(i, a)
                                                    : model.Masses().Force(i, a));
  if (op.form == MsdGetForm::kList && op.axis >= 0) {
    v[0] = v[op.axis];  // massesPosXL..ZL: one axis
    return 1;
  }
  return dims;
}

bool AnswersLinks(const MsdOp& op) {
  return op.selector == MsdSelector::kLinksLengths || op.selector == MsdSelector::kLinksPos;
}

template <typename S>
void Answer(const Model<S>& model, const MsdOp& op, int i, MsdAnswerSink& sink) {
  double v[kMsdEchoValues];
  const int n = Values(model, op, i, v);
  const bool link = AnswersLinks(op);
  sink.Answer(op, link ? model.Links().Id(i) : model.Masses().Id(i),
              link ? model.Directory().LinkName(i) : model.Directory().MassName(i), v, n);
}

// A statistic's name: made at load, so the audio thread meets no guard of a local static.
const std::string kNoName;

// get SELMean, SELStd: over every element, per value, in two passes (the mean, then the mean
// squared deviation: never negative, unlike msd's E[x²] - E[x]²). No element, no answer.
template <typename S>
bool AnswerStatistic(const Model<S>& model, const MsdOp& op, MsdAnswerSink& sink) {
  const bool link = AnswersLinks(op);
  const int n = link ? model.LinkCount() - model.FlockLinkCount() : model.MassCount();
  if (n == 0) return false;
  double v[kMsdEchoValues], mean[kMsdEchoValues] = {}, dev[kMsdEchoValues] = {};
  int count = 0;
  for (int i = 0; i < n; ++i) {
    count = Values(model, op, i, v);
    for (int k = 0; k < count; ++k) mean[k] += v[k];
  }
  for (int k = 0; k < count; ++k) mean[k] /= n;
  if (op.form == MsdGetForm::kStd) {
    for (int i = 0; i < n; ++i) {
      Values(model, op, i, v);
      for (int k = 0; k < count; ++k) dev[k] += (v[k] - mean[k]) * (v[k] - mean[k]);
    }
    for (int k = 0; k < count; ++k) mean[k] = std::sqrt(dev[k] / n);
  }
  sink.Answer(op, -1, kNoName, mean, count);
  return true;
}

// Names stand for every mass carrying them, and every pair is linked: a product bounded
// here, before any link is made (docs/scenes.md, "Limits").
template <typename S>
void CheckLinkProduct(const Model<S>& model, const MsdOp& op) {
  long long a = 0, b = 0;
  ForEach(model, op.target, false, false, [&](int) { ++a; });
  ForEach(model, op.second, false, false, [&](int) { ++b; });
  if (a * b > kMaxLinksByName)
    Fail("m1", "names " + std::to_string(a) + " x " + std::to_string(b) +
                   " masses: " + std::to_string(a * b) + " links; one link message makes at most " +
                   std::to_string(kMaxLinksByName));
  if (model.LinkCount() + a * b > kMaxLinks)
    Fail("m1", "makes more than " + std::to_string(kMaxLinks) + " links");
}

}  // namespace

template <typename S>
void ResolveIds(const Model<S>& model, const MsdRef& ref, bool links, const char* field,
                std::vector<int>& ids) {
  const MsdTarget t = Resolve(model, ref, links, field);
  ForEach(model, t, links, false,
          [&](int i) { ids.push_back(links ? model.Links().Id(i) : model.Masses().Id(i)); });
}

template <typename S>
void ResolveMsdMessage(Model<S>& model, const MsdMessage& m, MsdProgram& program) {
  MsdOp op;
  op.verb = m.verb;
  op.axis = m.axis;
  op.value = m.value;
  op.mobile = m.mobile;
  op.link = m.link;
  op.vector = m.vector;
  op.selector = m.selector;
  op.form = m.form;
  op.restoreId = m.restoreId;
  if (m.restoreId >= 0) CheckRestore(model, m);
  switch (m.verb) {
    case MsdVerb::kMass:
      ResolveNewName(model, m.name, op, program);
      break;
    case MsdVerb::kLink:
    case MsdVerb::kTangentialLink:
    case MsdVerb::kNormalLink:
      op.target = Resolve(model, m.target, false, "m1");
      op.second = Resolve(model, m.second, false, "m2");
      CheckLinkProduct(model, op);
      if (m.link.kind == LinkKind::kTable) ResolveTable(model, m.table, op, program);
      ResolveNewName(model, m.name, op, program);
      break;
    case MsdVerb::kWallMin:
    case MsdVerb::kWallMax:
    case MsdVerb::kGrabMass:
    case MsdVerb::kBang:
    case MsdVerb::kRestore:
    case MsdVerb::kClear:
      break;
    case MsdVerb::kList:
    case MsdVerb::kInfos:
      break;
    case MsdVerb::kGet: {
      op.form = m.form;
      const bool links = AnswersLinks(op);
      if (m.rangeLast >= 0) {
        op.target = {MsdTarget::Kind::kRange, m.target.id, m.rangeLast, 0};
        op.form = MsdGetForm::kNo;
      } else if (m.target.id >= 0 || !m.target.name.empty()) {
        op.target = Resolve(model, m.target, links, links ? "l" : "m");
        op.form = m.target.id >= 0 ? MsdGetForm::kNo : MsdGetForm::kId;
      }
      // get SEL e1 e2 ...: one op an element, answered in turn as msd does.
      for (size_t k = 1; k < m.elements.size(); ++k) {
        program.ops.push_back(op);
        MsdOp& next = program.ops.back();
        next.target = Resolve(model, m.elements[k - 1], links, links ? "l" : "m");
        next.form = m.elements[k - 1].id >= 0 ? MsdGetForm::kNo : MsdGetForm::kId;
      }
      if (m.elements.size() > 1) {
        op.target = Resolve(model, m.elements.back(), links, links ? "l" : "m");
        op.form = m.elements.back().id >= 0 ? MsdGetForm::kNo : MsdGetForm::kId;
      }
      break;
    }
    case MsdVerb::kSetMassName:
    case MsdVerb::kSetLinkName:
      op.target = Resolve(model, m.target, m.verb == MsdVerb::kSetLinkName,
                          m.verb == MsdVerb::kSetLinkName ? "l" : "m");
      ResolveNewName(model, m.name, op, program);
      break;
    case MsdVerb::kSetTableScale:
      Resolve(model, m.target, true, "l");
      Fail("setLtab",
           "a table link here reads its force from a file of elongation-force pairs "
           "(tabLink NAME m1 m2 K D TABLE); it has no table length to set");
    default:
      op.target = Resolve(model, m.target, TargetsLinks(m.verb), TargetsLinks(m.verb) ? "l" : "m");
      break;
  }
  program.ops.push_back(op);
}

template <typename S>
MsdResult ApplyMsdOp(Model<S>& model, const MsdOp& op, MsdProgram& program,
                     MsdAnswerSink* answers) noexcept {
  std::vector<std::string>& names = program.names;
  const bool links = TargetsLinks(op.verb) || (op.verb == MsdVerb::kGet && AnswersLinks(op));
  bool found = true;
  switch (op.verb) {
    case MsdVerb::kMass: {
      if (op.newName >= 0 &&
          !model.Directory().AdoptName(names[static_cast<size_t>(op.newName)], op.nameId))
        return MsdResult::kNoRoom;
      if (op.restoreId >= 0 && (op.restoreId >= model.Directory().NextMassId() ||
                                model.Directory().MassIndexOfId(op.restoreId) >= 0))
        return MsdResult::kRefused;
      return model.TryAddMass(
                 {.mass = op.value, .mobile = op.mobile},
                 {.nameId = op.nameId, .position = op.vector.data(), .restoreId = op.restoreId}) >=
                     0
                 ? MsdResult::kApplied
                 : MsdResult::kNoRoom;
    }
    case MsdVerb::kLink:
    case MsdVerb::kTangentialLink:
    case MsdVerb::kNormalLink: {
      if (op.newName >= 0 &&
          !model.Directory().AdoptName(names[static_cast<size_t>(op.newName)], op.nameId))
        return MsdResult::kNoRoom;
      if (op.newTable >= 0 && !model.Directory().AdoptTable(
                                  program.tables[static_cast<size_t>(op.newTable)], op.tableId))
        return MsdResult::kNoRoom;
      if (op.restoreId >= 0 && (op.restoreId >= model.Directory().NextLinkId() ||
                                model.Directory().LinkIndexOfId(op.restoreId) >= 0))
        return MsdResult::kRefused;
      bool fits = true, any = false;
      // A name stands for every mass that carries it: every pair is linked, as msd does.
      ForEach(model, op.target, false, false, [&](int a) {
        ForEach(model, op.second, false, false, [&](int b) {
          any = true;
          if (a == b) return;
          fits &= model.TryAddLink(op.link, {.nameId = op.nameId,
                                             .mass1 = a,
                                             .mass2 = b,
                                             .direction = op.vector.data(),
                                             .tableId = op.tableId,
                                             .restoreId = op.restoreId}) >= 0;
        });
      });
      if (!any) return MsdResult::kMissing;
      return fits ? MsdResult::kApplied : MsdResult::kNoRoom;
    }
    case MsdVerb::kDeleteMass:
      found = ForEach(model, op.target, false, true, [&](int i) { model.DeleteMass(i); });
      break;
    case MsdVerb::kDeleteLink:
      found = ForEach(model, op.target, true, true, [&](int l) { model.DeleteLink(l); });
      break;
    case MsdVerb::kForce:
    case MsdVerb::kPosition:
    case MsdVerb::kSpeed: {
      const S v = static_cast<S>(op.value);
      found = ForEach(model, op.target, false, false, [&](int i) {
        if (op.verb == MsdVerb::kForce)
          model.AddForce(i, op.axis, v);
        else if (op.verb == MsdVerb::kPosition)
          model.SetPosition(i, op.axis, v);
        else
          model.SetSpeed(i, op.axis, v);
      });
      break;
    }
    case MsdVerb::kWallMin:
      model.SetWallMin(op.axis, static_cast<S>(op.value));
      break;
    case MsdVerb::kWallMax:
      model.SetWallMax(op.axis, static_cast<S>(op.value));
      break;
    case MsdVerb::kSetMass:
      found = ForEach(model, op.target, false, false,
                      [&](int i) { model.SetMass(i, static_cast<S>(op.value)); });
      break;
    case MsdVerb::kSetFixed:
    case MsdVerb::kSetMobile:
      found = ForEach(model, op.target, false, false,
                      [&](int i) { model.SetMobile(i, op.verb == MsdVerb::kSetMobile); });
      break;
    case MsdVerb::kSetLinkKind: {
      bool fits = true;
      found = ForEach(model, op.target, true, false, [&](int l) {
        fits &= model.TrySetLinkKind(l, op.link.kind, op.vector.data());
      });
      if (found && !fits) return MsdResult::kNoRoom;
      break;
    }
    case MsdVerb::kGrabMass: {
      S point[kMaxDims];
      for (int a = 0; a < model.Dims(); ++a) point[a] = static_cast<S>(op.vector[a]);
      const std::span<const S> p(point, static_cast<size_t>(model.Dims()));
      if (!op.mobile)
        model.Release();
      else if (model.Grabbed() < 0)
        model.Grab(p);
      else
        model.MoveGrab(p);
      break;
    }
    case MsdVerb::kBang:
      model.Step();
      break;
    case MsdVerb::kRestore:
      return MsdResult::kRestore;
    case MsdVerb::kClear:
      model.Clear();
      break;
    case MsdVerb::kGet:
      if (!answers) break;
      if (op.form == MsdGetForm::kMean || op.form == MsdGetForm::kStd)
        AnswerStatistic(model, op, *answers);
      else
        found = ForEach(
            model, op.target, links, false, [&](int i) { Answer(model, op, i, *answers); }, true);
      answers->EndOp(op);
      break;
    case MsdVerb::kList:
      if (!answers) break;
      ForEach(model, op.target, false, false, [&](int i) { Answer(model, op, i, *answers); });
      answers->EndOp(op);
      break;
    case MsdVerb::kInfos: {
      if (!answers) break;
      ForEach(model, op.target, false, false, [&](int i) { Answer(model, op, i, *answers); });
      MsdOp linkOp = op;  // the links' echoes: selector kLinksPos names them Link
      linkOp.selector = MsdSelector::kLinksPos;
      ForEach(model, op.target, true, false, [&](int l) { Answer(model, linkOp, l, *answers); });
      answers->EndOp(op);
      break;
    }
    case MsdVerb::kSetMassName:
    case MsdVerb::kSetLinkName: {
      if (op.newName >= 0 &&
          !model.Directory().AdoptName(names[static_cast<size_t>(op.newName)], op.nameId))
        return MsdResult::kNoRoom;
      const bool link = op.verb == MsdVerb::kSetLinkName;
      found = ForEach(model, op.target, link, false, [&](int i) {
        if (link)
          model.Directory().SetLinkNameId(i, op.nameId);
        else
          model.Directory().SetMassNameId(i, op.nameId);
      });
      break;
    }
    default:
      found = ForEach(model, op.target, true, false,
                      [&](int l) { SetLinkValue(model, op.verb, l, op.value); });
      break;
  }
  return found || op.target.kind == MsdTarget::Kind::kAll ? MsdResult::kApplied
                                                          : MsdResult::kMissing;
}

template <typename S>
int MsdEchoValues(const Model<S>& model, bool link, int index, double* v) noexcept {
  MsdOp op;
  op.form = MsdGetForm::kInfo;
  op.selector = link ? MsdSelector::kLinksPos : MsdSelector::kMassesPos;
  return Values(model, op, index, v);
}

template <typename S>
void GrowFor(Model<S>& model, const MsdOp& op) {
  long long pairs = 0;
  if (op.verb == MsdVerb::kLink || op.verb == MsdVerb::kTangentialLink ||
      op.verb == MsdVerb::kNormalLink) {
    long long a = 0, b = 0;
    ForEach(model, op.target, false, false, [&](int) { ++a; });
    ForEach(model, op.second, false, false, [&](int) { ++b; });
    pairs = a * b;
  } else if (op.verb == MsdVerb::kSetLinkKind && op.link.kind != LinkKind::kPlain) {
    ForEach(model, op.target, true, false, [&](int) { ++pairs; });
  } else if (op.verb != MsdVerb::kMass && op.verb != MsdVerb::kSetMassName &&
             op.verb != MsdVerb::kSetLinkName) {
    return;
  }
  typename Model<S>::Capacity room = model.Capacities();
  const typename Model<S>::Capacity before = room;
  // Geometric growth, so a script of many creations builds in linear time.
  auto grow = [](std::size_t& cap, std::size_t need) {
    if (cap < need) cap = std::max(need, cap + cap / 2);
  };
  const auto masses = static_cast<std::size_t>(model.MassCount());
  const auto links = static_cast<std::size_t>(model.LinkCount());
  const auto p = static_cast<std::size_t>(pairs);
  if (op.verb == MsdVerb::kMass) grow(room.masses, masses + 1);
  const bool rename = op.verb == MsdVerb::kSetMassName || op.verb == MsdVerb::kSetLinkName;
  if (op.verb != MsdVerb::kMass && op.verb != MsdVerb::kSetLinkKind && !rename)
    grow(room.links, links + p);
  if (op.link.kind != LinkKind::kPlain && op.verb != MsdVerb::kMass && !rename)
    grow(room.sideRows, links + p);
  grow(room.names, static_cast<std::size_t>(model.Directory().NameCount()) + 1);
  if (op.newTable >= 0)
    grow(room.tables, static_cast<std::size_t>(model.Directory().TableCount()) + 1);
  // A creation reserves even when Capacities() shows room: it reports the elements' arrays,
  // and a copy of a model (vectors copied at their size) may hold less in the others (the tick
  // plan's rows) once a deletion has freed an element: a scheduled deletion followed by a
  // creation was refused. Reserving what is there already costs nothing.
  const bool creates = CreatesElements(op.verb) || op.verb == MsdVerb::kSetLinkKind;
  if (creates || room.masses != before.masses || room.links != before.links ||
      room.sideRows != before.sideRows || room.names != before.names ||
      room.tables != before.tables)
    model.ReserveCapacity(room);
}

template <typename S>
MsdResult RunMsdMessage(Model<S>& model, const MsdMessage& message, MsdAnswerSink* answers) {
  MsdProgram program;
  ResolveMsdMessage(model, message, program);  // one op, or one an element of a get
  MsdResult r = MsdResult::kApplied;
  for (const MsdOp& op : program.ops) {
    GrowFor(model, op);
    r = op.verb == MsdVerb::kRestore ? MsdResult::kApplied
                                     : ApplyMsdOp(model, op, program, answers);
    if (r == MsdResult::kNoRoom || r == MsdResult::kRefused)
      Fail("message", "refused by the model (a position beyond the guard limit of 1e9?)");
  }
  return r;
}

template void ResolveIds(const Model<float>&, const MsdRef&, bool, const char*, std::vector<int>&);
template void ResolveIds(const Model<double>&, const MsdRef&, bool, const char*, std::vector<int>&);
template void ResolveMsdMessage(Model<float>&, const MsdMessage&, MsdProgram&);
template void ResolveMsdMessage(Model<double>&, const MsdMessage&, MsdProgram&);
template MsdResult ApplyMsdOp(Model<float>&, const MsdOp&, MsdProgram&, MsdAnswerSink*) noexcept;
template MsdResult ApplyMsdOp(Model<double>&, const MsdOp&, MsdProgram&, MsdAnswerSink*) noexcept;
template int MsdEchoValues(const Model<float>&, bool, int, double*) noexcept;
template int MsdEchoValues(const Model<double>&, bool, int, double*) noexcept;
template void GrowFor(Model<float>&, const MsdOp&);
template void GrowFor(Model<double>&, const MsdOp&);
template MsdResult RunMsdMessage(Model<float>&, const MsdMessage&, MsdAnswerSink*);
template MsdResult RunMsdMessage(Model<double>&, const MsdMessage&, MsdAnswerSink*);

}  // namespace msd
