#include "pd/msd_object.h"

#include <utility>

#include "engine/msd_program.h"

namespace msd::pd {

namespace {

OutAtom Number(double v) {
  return OutAtom{true, v, {}};
}
OutAtom Symbol(const std::string& s) {
  return OutAtom{false, 0, s};
}

// msd's echo selector of a link message: Link between two numbers, iLink when a name stands
// for masses; tLink, nLink, tabLink (and sLink, ours) by kind.
const char* LinkEcho(const MsdMessage& m) {
  const bool byName = m.target.id < 0 || m.second.id < 0;
  if (m.verb == MsdVerb::kTangentialLink)
    return byName && m.target.id < 0 && m.second.id < 0 ? "iLink" : "tLink";
  if (m.verb == MsdVerb::kNormalLink) return "nLink";
  if (m.link.kind == LinkKind::kTable) return "tabLink";
  if (m.link.kind == LinkKind::kSeries) return "sLink";
  return byName ? "iLink" : "Link";
}

}  // namespace

void MsdOutletSink::Answer(const MsdOp& op, int id, const std::string& name, const double* v,
                           int count) {
  if (op.form == MsdGetForm::kList) {  // gathered, sent by EndOp
    for (int i = 0; i < count; ++i) list_.push_back(Number(v[i]));
    return;
  }
  std::vector<OutAtom> atoms;
  // SEL NO, SELNo NO: the creation number; SELName ID, SELId ID: the name; statistics: none.
  const bool byName = op.form == MsdGetForm::kName || op.form == MsdGetForm::kId;
  if (op.form == MsdGetForm::kInfo) {
    atoms.push_back(Number(id));
    atoms.push_back(Symbol(name));
  } else if (id >= 0) {
    atoms.push_back(byName ? Symbol(name) : Number(id));
  }
  for (int i = 0; i < count; ++i) atoms.push_back(Number(v[i]));
  out_(op.form == MsdGetForm::kInfo ? 1 : 0, MsdAnswerName(op.selector, op.form, op.axis), atoms);
}

void MsdOutletSink::EndOp(const MsdOp& op) {
  if (op.form != MsdGetForm::kList) return;
  out_(0, MsdAnswerName(op.selector, op.form, op.axis), list_);
  list_.clear();
}

MsdObject::MsdObject(int dims, OutFn out) : dims_(dims), out_(std::move(out)), model_(dims) {}

std::vector<OutAtom> MsdObject::EchoAtoms(bool link, int index) const {
  double v[kMsdEchoValues];
  const int n = MsdEchoValues(model_, link, index, v);
  std::vector<OutAtom> atoms;
  atoms.push_back(Number(link ? model_.LinkId(index) : model_.MassId(index)));
  atoms.push_back(Symbol(link ? model_.LinkName(index) : model_.MassName(index)));
  for (int i = 0; i < n; ++i) atoms.push_back(Number(v[i]));
  return atoms;
}

void MsdObject::Echo(const char* selector, bool link, int index) {
  out_(1, selector, EchoAtoms(link, index));
}

void MsdObject::Reset() {
  model_.Clear();  // msd's clear: numbers start again from 0; the walls stay, as in msd
  out_(1, "Reset", {});
}

void MsdObject::Message(std::string_view selector, std::span<const MsdArg> args) {
  const MsdMessage m = ParseMsdMessage(selector, args, dims_);
  if (m.verb == MsdVerb::kClear) return Reset();
  if (m.verb == MsdVerb::kRestore)
    throw ScriptError(
        "restore: an msd object has no state at load to go back to (reset clears it)");
  const int massesBefore = model_.NextMassId(), linksBefore = model_.NextLinkId();
  // A deletion echoes what it deleted, links first: their echoes are taken before.
  std::vector<std::pair<int, std::vector<OutAtom>>> masses, links;
  if (m.verb == MsdVerb::kDeleteMass || m.verb == MsdVerb::kDeleteLink) {
    for (int l = 0; l < model_.LinkCount(); ++l)
      links.emplace_back(model_.LinkId(l), EchoAtoms(true, l));
    if (m.verb == MsdVerb::kDeleteMass)
      for (int i = 0; i < model_.MassCount(); ++i)
        masses.emplace_back(model_.MassId(i), EchoAtoms(false, i));
  }
  MsdOutletSink sink(out_);
  RunMsdMessage(model_, m, &sink);
  for (int id = massesBefore; id < model_.NextMassId(); ++id)
    if (const int i = model_.MassIndexOfId(id); i >= 0) Echo("Mass", false, i);
  for (int id = linksBefore; id < model_.NextLinkId(); ++id)
    if (const int l = model_.LinkIndexOfId(id); l >= 0) Echo(LinkEcho(m), true, l);
  for (const auto& [id, atoms] : links)
    if (model_.LinkIndexOfId(id) < 0) out_(1, "Link deleted", atoms);
  for (const auto& [id, atoms] : masses)
    if (model_.MassIndexOfId(id) < 0) out_(1, "Mass deleted", atoms);
}

}  // namespace msd::pd
