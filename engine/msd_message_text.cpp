#include "engine/msd_message_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace msd {

namespace {

std::string Ref(const MsdRef& r) {
  return r.id >= 0 ? std::to_string(r.id) : r.name;
}

const char* SetVerb(MsdVerb v) {
  switch (v) {
    case MsdVerb::kSetStiffness:
      return "setK";
    case MsdVerb::kSetDamping:
      return "setD";
    case MsdVerb::kSetGroundDamping:
      return "setD2";
    case MsdVerb::kSetRestLength:
      return "setL";
    case MsdVerb::kSetMinLength:
      return "setLMin";
    case MsdVerb::kSetMaxLength:
      return "setLMax";
    case MsdVerb::kSetPower:
      return "setPow";
    case MsdVerb::kSetMass:
      return "setM";
    default:
      return nullptr;
  }
}

const char* KindWord(LinkKind k) {
  return k == LinkKind::kTangential ? "tangential" : k == LinkKind::kNormal ? "normal" : "plain";
}

// "X", "Y", "Z" for the first three axes, else the N form with its DIM.
std::string Axis(const char* stem, int axis, bool suffix) {
  if (axis < 3) {
    const char letter[2] = {static_cast<char>('X' + axis), 0};
    return suffix ? std::string(stem) + letter : std::string(letter) + stem;
  }
  return (suffix ? std::string(stem) + "N " : std::string("N") + stem + " ") +
         std::to_string(axis + 1);
}

}  // namespace

const char* LinkVerb(LinkKind k) {
  switch (k) {
    case LinkKind::kTangential:
      return "tLink";
    case LinkKind::kNormal:
      return "nLink";
    case LinkKind::kSeries:
      return "sLink";
    case LinkKind::kTable:
      return "tabLink";
    case LinkKind::kSigned:  // no msd verb: a script cannot hold one (docs/mdl.md)
    case LinkKind::kSignedQuadratic:
    case LinkKind::kSignedCubic:
    case LinkKind::kSignedPluck:
    case LinkKind::kSignedBow:
    case LinkKind::kSignedConstant:
    case LinkKind::kSignedClipped:
    case LinkKind::kSignedBowSmooth:
    case LinkKind::kPlain:
      break;
  }
  return "link";
}

std::string MsdNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string FormatMsdMessage(const MsdMessage& m, int dims) {
  std::string o;
  const auto add = [&o](const std::string& w) {
    if (!o.empty()) o += ' ';
    o += w;
  };
  if (m.restoreId >= 0) {
    add("undelete");
    add(std::to_string(m.restoreId));
  }
  if (const char* set = SetVerb(m.verb)) {
    add(set);
    add(Ref(m.target));
    add(MsdNumber(m.value));
    return o;
  }
  switch (m.verb) {
    case MsdVerb::kMass:
      add("mass");
      add(m.name);
      add(m.mobile ? "mobile" : "fixed");
      add(MsdNumber(m.value));
      for (int i = 0; i < dims; ++i) add(MsdNumber(m.vector[i]));
      break;
    case MsdVerb::kLink:
    case MsdVerb::kTangentialLink:
    case MsdVerb::kNormalLink:
      add(LinkVerb(m.link.kind));
      add(m.name);
      add(Ref(m.target));
      add(Ref(m.second));
      add(MsdNumber(m.link.stiffness));
      add(MsdNumber(m.link.damping));
      for (int i = 0; i < m.vectorSize; ++i) add(MsdNumber(m.vector[i]));
      if (m.link.kind == LinkKind::kTable) add(m.table);
      add(MsdNumber(m.link.power));
      add(MsdNumber(m.link.minLength));
      add(MsdNumber(m.link.maxLength));
      break;
    case MsdVerb::kDeleteMass:
    case MsdVerb::kDeleteLink:
      add(m.verb == MsdVerb::kDeleteMass ? "deleteMass" : "deleteLink");
      add(Ref(m.target));
      break;
    case MsdVerb::kForce:
    case MsdVerb::kPosition:
    case MsdVerb::kSpeed:
      add(Axis(m.verb == MsdVerb::kForce      ? "force"
               : m.verb == MsdVerb::kPosition ? "pos"
                                              : "speed",
               m.axis, true));
      add(Ref(m.target));
      add(MsdNumber(m.value));
      break;
    case MsdVerb::kWallMin:
    case MsdVerb::kWallMax:
      add(Axis(m.verb == MsdVerb::kWallMin ? "min" : "max", m.axis, false));
      add(MsdNumber(m.value));
      break;
    case MsdVerb::kSetFixed:
    case MsdVerb::kSetMobile:
      add(m.verb == MsdVerb::kSetFixed ? "setFixed" : "setMobile");
      add(Ref(m.target));
      break;
    case MsdVerb::kSetLinkKind:
      add("setLinkKind");
      add(Ref(m.target));
      add(KindWord(m.link.kind));
      for (int i = 0; i < m.vectorSize; ++i) add(MsdNumber(m.vector[i]));
      break;
    case MsdVerb::kGrabMass:
      add("grabMass");
      for (int i = 0; i < dims; ++i) add(MsdNumber(m.vector[i]));
      add(m.mobile ? "1" : "0");
      break;
    case MsdVerb::kBang:
      add("bang");
      break;
    case MsdVerb::kRestore:
      add("restore");
      break;
    case MsdVerb::kClear:
      add("reset");
      break;
    case MsdVerb::kGet:
      add(std::string("get ") + MsdAnswerName(m.selector, m.form));
      if (m.elements.empty() && (m.target.id >= 0 || !m.target.name.empty())) add(Ref(m.target));
      for (const MsdRef& e : m.elements) add(Ref(e));
      if (m.rangeLast >= 0) add(std::to_string(m.rangeLast));
      break;
    case MsdVerb::kList:
      add(MsdAnswerName(m.selector, m.form, m.axis));
      break;
    case MsdVerb::kInfos:
      add("infosL");
      break;
    case MsdVerb::kSetMassName:
    case MsdVerb::kSetLinkName:
      add(m.verb == MsdVerb::kSetMassName ? "setMassId" : "setLinkId");
      add(Ref(m.target));
      add(m.name);
      break;
    case MsdVerb::kSetTableScale:
      add("setLtab");
      add(Ref(m.target));
      add(MsdNumber(m.value));
      break;
    default:
      break;
  }
  return o;
}

}  // namespace msd
