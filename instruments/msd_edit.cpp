#include "instruments/msd_edit.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "instruments/msd_script.h"

namespace msd {

namespace {

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw ScriptError("edit: " + field + ": " + what);
}

bool ParseId(const std::string& s, int& id) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), id);
  return ec == std::errc() && p == s.data() + s.size() && id >= 0;
}

// Indices of the elements a word names, highest first, so deletions keep the rest valid.
template <typename S>
std::vector<int> Elements(const Model<S>& model, const std::string& word, bool links) {
  std::vector<int> out;
  int id;
  if (ParseId(word, id)) {
    const int i = links ? model.LinkIndexOfId(id) : model.MassIndexOfId(id);
    if (i < 0)
      Fail(links ? "l" : "m",
           std::string("no ") + (links ? "link" : "mass") + " has creation number " + word);
    out.push_back(i);
  } else {
    if (links)
      model.LinksNamed(word, out);
    else
      model.MassesNamed(word, out);
    if (out.empty())
      Fail(links ? "l" : "m",
           std::string("no ") + (links ? "link" : "mass") + " is named '" + word + "'");
  }
  std::sort(out.rbegin(), out.rend());
  return out;
}

double ParseFinite(const std::string& v, const std::string& field) {
  double value = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(value))
    Fail(field, "'" + v + "' is not a finite number");
  return value;
}

// "setLinkKind l plain" or "setLinkKind l tangential|normal x1 .. xN".
template <typename S>
void ResolveLinkKind(const Model<S>& model, const std::vector<std::string>& w,
                     std::vector<EditOp>& ops) {
  if (w.size() < 3) Fail("setLinkKind", "takes l KIND [x1 .. xN]");
  EditOp op;
  op.kind = EditOp::Kind::kSetLinkKind;
  const std::string& kind = w[2];
  LinkKind k;
  if (kind == "plain")
    k = LinkKind::kPlain;
  else if (kind == "tangential")
    k = LinkKind::kTangential;
  else if (kind == "normal")
    k = LinkKind::kNormal;
  else
    Fail("kind", "'" + kind + "' is not plain, tangential or normal");
  const size_t values = k == LinkKind::kPlain ? 0 : static_cast<size_t>(model.Dims());
  if (w.size() != 3 + values)
    Fail("setLinkKind", kind + " takes " + std::to_string(values) + " vector values (dims " +
                            std::to_string(model.Dims()) + "), got " +
                            std::to_string(w.size() - 3));
  double norm = 0;
  for (size_t a = 0; a < values; ++a) {
    op.direction[a] = ParseFinite(w[3 + a], "x" + std::to_string(a + 1));
    norm += op.direction[a] * op.direction[a];
  }
  if (values > 0 && !(norm > 0)) Fail("x1", "the vector is zero");
  op.value = static_cast<double>(static_cast<int>(k));
  for (int i : Elements(model, w[1], true)) {
    op.index = i;
    ops.push_back(op);
  }
}

}  // namespace

template <typename S>
void ResolveMsdEdit(const Model<S>& model, const std::string& message, std::vector<EditOp>& ops) {
  std::istringstream in(message);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  if (w.empty()) Fail("message", "empty");
  const std::string& verb = w[0];
  if (verb == "setLinkKind") return ResolveLinkKind(model, w, ops);
  struct Form {
    const char* verb;
    EditOp::Kind kind;
    bool link, value;
  };
  static const Form kForms[] = {
      {"setLMin", EditOp::Kind::kSetMinLength, true, true},
      {"setLMax", EditOp::Kind::kSetMaxLength, true, true},
      {"setD2", EditOp::Kind::kSetGroundDamping, true, true},
      {"setPow", EditOp::Kind::kSetPower, true, true},
      {"setFixed", EditOp::Kind::kSetMobile, false, false},
      {"setMobile", EditOp::Kind::kSetMobile, false, false},
      {"deleteMass", EditOp::Kind::kDeleteMass, false, false},
      {"deleteLink", EditOp::Kind::kDeleteLink, true, false},
  };
  const Form* form = nullptr;
  for (const Form& f : kForms)
    if (verb == f.verb) form = &f;
  if (!form)
    Fail(verb,
         "not a structural edit (setLMin, setLMax, setD2, setPow, setFixed, setMobile, "
         "deleteMass, deleteLink, setLinkKind)");
  const size_t args = form->value ? 2 : 1;
  if (w.size() != args + 1)
    Fail(verb, "takes " + std::string(form->link ? "l" : "m") + (form->value ? " v" : "") +
                   ", got " + std::to_string(w.size() - 1) + " arguments");
  double value = verb == "setMobile" ? 1.0 : 0.0;
  if (form->value) {
    const std::string& v = w[2];
    const bool infinite = verb == "setLMax" && (v == "inf" || v == "+inf");
    if (infinite) {
      value = HUGE_VAL;
    } else {
      value = ParseFinite(v, "v");
    }
  }
  for (int i : Elements(model, w[1], form->link)) ops.push_back({form->kind, i, value});
}

template void ResolveMsdEdit(const Model<float>&, const std::string&, std::vector<EditOp>&);
template void ResolveMsdEdit(const Model<double>&, const std::string&, std::vector<EditOp>&);

}  // namespace msd
