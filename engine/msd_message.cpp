#include "engine/msd_message.h"

#include <charconv>
#include <cmath>

#include "engine/limits.h"
#include "engine/msd_name.h"

namespace msd {

namespace {

bool ParseDouble(std::string_view s, double& out) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last;
}

bool ParseInt(std::string_view s, long long& out) {
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

[[noreturn]] void Fail(const std::string& field, const std::string& what) {
  throw ScriptError(field + ": " + what);
}

void CheckNameLength(std::string_view name, const std::string& field) {
  if (name.size() > kMaxNameBytes)
    Fail(field, "a name of " + std::to_string(name.size()) + " bytes ('" + EchoToken(name) +
                    "'); at most " + std::to_string(kMaxNameBytes));
}

// The arguments of one message, read by position with the field names of annex .1.
class Args {
 public:
  Args(std::string_view verb, std::span<const MsdArg> args) : verb_(verb), args_(args) {}
  std::string Verb() const { return std::string(verb_); }
  bool IsNumber(size_t i) const { return args_[i].isNumber; }
  size_t Count() const { return args_.size(); }
  std::string Text(size_t i) const {
    if (!args_[i].isNumber) return std::string(args_[i].text);
    char buf[32];
    auto [p, ec] = std::to_chars(buf, buf + sizeof buf, args_[i].number);
    return ec == std::errc() ? std::string(buf, p) : std::string("?");
  }
  void Expect(size_t lo, size_t hi, const std::string& form) const {
    if (Count() >= lo && Count() <= hi) return;
    Fail(Verb(), "takes " + form + ", got " + std::to_string(Count()) + " argument" +
                     (Count() == 1 ? "" : "s"));
  }
  // A finite number; `limit` also lets +-inf through (walls, Lmax).
  double Number(size_t i, const std::string& field, bool limit = false) const {
    double v = args_[i].number;
    if (!args_[i].isNumber && !ParseDouble(args_[i].text, v))
      Fail(field, "\'" + EchoToken(Text(i)) + "' is not a number");
    if (std::isnan(v) || (!limit && !std::isfinite(v)))
      Fail(field, "\'" + EchoToken(Text(i)) + "' is not finite");
    return v;
  }
  MsdRef Ref(size_t i, const std::string& field) const {
    MsdRef r;
    long long id = 0;
    bool whole = false;
    if (args_[i].isNumber) {
      const double v = args_[i].number;
      whole = std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15;
      if (!whole) Fail(field, "\'" + EchoToken(Text(i)) + "' is not a creation number or a name");
      id = static_cast<long long>(v);
    } else {
      whole = ParseInt(args_[i].text, id);
    }
    if (!whole) {
      if (args_[i].text.empty()) Fail(field, "an empty name");
      CheckNameLength(args_[i].text, field);
      r.name = std::string(args_[i].text);
      return r;
    }
    if (id < 0 || id > std::numeric_limits<int>::max())
      Fail(field, "no element has creation number " + Text(i));
    r.id = static_cast<int>(id);
    return r;
  }
  // The name a creation gives its element (NAME), at most kMaxNameBytes.
  std::string Name(size_t i) const {
    std::string n = Text(i);
    CheckNameLength(n, "NAME");
    if (const std::string problem = NameProblem(n); !problem.empty())
      Fail("NAME", "'" + EchoToken(n) + "' " + problem);
    return n;
  }
  int Dim(size_t i, int dims) const {
    const double v = Number(i, "DIM");
    if (v != std::floor(v) || v < 1 || v > dims)
      Fail("DIM",
           "\'" + EchoToken(Text(i)) + "' is not a dimension from 1 to " + std::to_string(dims));
    return static_cast<int>(v) - 1;
  }
  // "X", "Y", "Z" of a verb's name, checked against the space.
  int Letter(char letter, int dims) const {
    const int axis = letter - 'X';
    if (axis >= dims)
      Fail(Verb(),
           "axis " + std::string(1, letter) + " does not exist in " + std::to_string(dims) + "-D");
    return axis;
  }

 private:
  std::string_view verb_;
  std::span<const MsdArg> args_;
};

std::string Form(const char* head, int dims) {
  return std::string(head) + "x" + std::to_string(dims);
}

// NAME m1 m2 K D [v1..vN] [Pow [Lmin [Lmax]]]: the tail is optional, value by value.
// sLink (series, engine/series_link.h) has the plain form: no vector. tabLink has a TABLE
// where the oriented kinds have their vector: the file of `elongation force` pairs.
void ParseLink(const Args& a, int dims, MsdMessage& m) {
  const bool oriented = m.link.kind == LinkKind::kTangential || m.link.kind == LinkKind::kNormal;
  const bool table = m.link.kind == LinkKind::kTable;
  const size_t base = 5 + (oriented ? static_cast<size_t>(dims) : 0) + (table ? 1 : 0);
  a.Expect(base, base + 3,
           std::string("NAME m1 m2 K D") + (oriented ? " v1..v" + std::to_string(dims) : "") +
               (table ? " TABLE" : "") + " [Pow [Lmin [Lmax]]]");
  if (table) {
    if (a.IsNumber(5) || a.Text(5).empty())
      Fail("TABLE", "\'" + EchoToken(a.Text(5)) + "' is not a file name");
    m.table = a.Text(5);
  }
  m.name = a.Name(0);
  m.target = a.Ref(1, "m1");
  m.second = a.Ref(2, "m2");
  m.link.stiffness = a.Number(3, "K");
  m.link.damping = a.Number(4, "D");
  if (oriented) {
    m.vectorSize = dims;
    for (int i = 0; i < dims; ++i) m.vector[i] = a.Number(5 + i, "v" + std::to_string(i + 1));
    if (!IsUsableDirection(m.vector.data(), dims)) Fail("v1", "the link's vector is zero");
  }
  if (a.Count() > base) m.link.power = a.Number(base, "Pow");
  if (a.Count() > base + 1) m.link.minLength = a.Number(base + 1, "Lmin");
  if (a.Count() > base + 2) m.link.maxLength = a.Number(base + 2, "Lmax", true);
}

void ParseMass(const Args& a, int dims, MsdMessage& m) {
  a.Expect(3 + dims, 3 + dims, Form("NAME mobile|fixed M x1..", dims));
  m.name = a.Name(0);
  const std::string kind = a.Text(1);
  if (kind == "mobile" || kind == "1")
    m.mobile = true;
  else if (kind == "fixed" || kind == "0")
    m.mobile = false;
  else
    Fail("mobile", "\'" + EchoToken(kind) + "' is not mobile, fixed, 1 or 0");
  m.value = a.Number(2, "M");
  if (!(m.value > 0)) Fail("M", "mass must be > 0, got " + a.Text(2));
  m.vectorSize = dims;
  for (int i = 0; i < dims; ++i) m.vector[i] = a.Number(3 + i, "x" + std::to_string(i + 1));
}

void ParseSetLinkKind(const Args& a, int dims, MsdMessage& m) {
  a.Expect(2, 2 + dims, "l plain|tangential|normal [v1..v" + std::to_string(dims) + "]");
  m.target = a.Ref(0, "l");
  const std::string kind = a.Text(1);
  if (kind == "plain")
    m.link.kind = LinkKind::kPlain;
  else if (kind == "tangential")
    m.link.kind = LinkKind::kTangential;
  else if (kind == "normal")
    m.link.kind = LinkKind::kNormal;
  else
    Fail("kind", "\'" + EchoToken(kind) + "' is not plain, tangential or normal");
  const size_t values = m.link.kind == LinkKind::kPlain ? 0 : static_cast<size_t>(dims);
  if (a.Count() != 2 + values)
    Fail("setLinkKind", kind + " takes " + std::to_string(values) + " vector values (dims " +
                            std::to_string(dims) + "), got " + std::to_string(a.Count() - 2));
  m.vectorSize = static_cast<int>(values);
  for (size_t i = 0; i < values; ++i) m.vector[i] = a.Number(2 + i, "v" + std::to_string(i + 1));
  if (values > 0 && !IsUsableDirection(m.vector.data(), dims)) Fail("v1", "the vector is zero");
}

void ParseGrab(const Args& a, int dims, MsdMessage& m) {
  a.Expect(dims + 1, dims + 1, Form("x1..", dims) + " grab(1|0)");
  m.vectorSize = dims;
  for (int i = 0; i < dims; ++i) m.vector[i] = a.Number(i, "x" + std::to_string(i + 1));
  const std::string grab = a.Text(dims);
  if (grab != "0" && grab != "1") Fail("grab", "\'" + EchoToken(grab) + "' is not 1 or 0");
  m.mobile = grab == "1";
}

// The selector of `get`: msd's base name and its suffix (Name, Mean, Std; L is msdsynth's old
// by-name form, `get massesPosL NAME`, still read as `get massesPos NAME`).
bool ParseSelector(std::string_view word, MsdSelector& sel, MsdGetForm& form, bool& oldByName) {
  static const struct {
    const char* base;
    MsdSelector sel;
  } kBases[] = {{"massesPos", MsdSelector::kMassesPos},
                {"massesSpeeds", MsdSelector::kMassesSpeeds},
                {"massesForces", MsdSelector::kMassesForces},
                {"linksLenghts", MsdSelector::kLinksLengths},  // msd's spelling
                {"linksLengths", MsdSelector::kLinksLengths},
                {"linksPos", MsdSelector::kLinksPos}};
  for (const auto& b : kBases) {
    const std::string_view base(b.base);
    if (!word.starts_with(base)) continue;
    const std::string_view rest = word.substr(base.size());
    sel = b.sel;
    oldByName = rest == "L";
    if (rest.empty() || oldByName)
      form = MsdGetForm::kEach;
    else if (rest == "Name")
      form = MsdGetForm::kName;
    else if (rest == "Mean")
      form = MsdGetForm::kMean;
    else if (rest == "Std")
      form = MsdGetForm::kStd;
    else
      continue;
    return true;
  }
  return false;
}

// get SELECTOR [e1 e2 ...]: each element a creation number or a name, answered in turn as
// msd does (SELNo, SELId); the Name, Mean and Std forms take none.
void ParseGet(const Args& a, MsdMessage& m) {
  a.Expect(1, kMaxGetElements + 1, "SELECTOR [e1 e2 ...]");
  bool oldByName = false;
  if (a.IsNumber(0) || !ParseSelector(a.Text(0), m.selector, m.form, oldByName))
    Fail("SELECTOR", "\'" + EchoToken(a.Text(0)) +
                         "' is not massesPos, massesSpeeds, massesForces, linksPos or "
                         "linksLenghts (alone or with Name, Mean or Std)");
  const bool links =
      m.selector == MsdSelector::kLinksLengths || m.selector == MsdSelector::kLinksPos;
  const std::string field = links ? "l" : "m";
  if (a.Count() == 1) {
    if (oldByName) Fail(a.Text(0), "takes a NAME");
    return;  // every element
  }
  if (m.form != MsdGetForm::kEach) Fail(a.Text(0), "takes no element");
  for (size_t i = 1; i < a.Count(); ++i) {
    m.elements.push_back(a.Ref(i, field));
    if (oldByName && m.elements.back().id >= 0)
      Fail(field, "\'" + EchoToken(a.Text(i)) + "' is not a name");
  }
  m.target = m.elements.front();
}

}  // namespace

std::string EchoToken(std::string_view token) {
  constexpr std::size_t kMax = 80;
  if (token.size() <= kMax) return std::string(token);
  std::size_t cut = kMax;
  while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
  return std::string(token.substr(0, cut)) + "\u2026";
}

bool IsUsableDirection(const double* v, int n) {
  // Finite values whose sum of squares is not zero; it may overflow (1e200 1e200): the model
  // scales such a vector when it normalises it.
  double norm = 0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
    norm += v[i] * v[i];
  }
  return norm > 0;
}

bool CreatesElements(MsdVerb v) {
  return v == MsdVerb::kMass || v == MsdVerb::kLink || v == MsdVerb::kTangentialLink ||
         v == MsdVerb::kNormalLink;
}

bool TargetsLinks(MsdVerb v) {
  switch (v) {
    case MsdVerb::kDeleteLink:
    case MsdVerb::kSetStiffness:
    case MsdVerb::kSetDamping:
    case MsdVerb::kSetGroundDamping:
    case MsdVerb::kSetRestLength:
    case MsdVerb::kSetMinLength:
    case MsdVerb::kSetMaxLength:
    case MsdVerb::kSetPower:
    case MsdVerb::kSetLinkKind:
    case MsdVerb::kSetLinkName:
    case MsdVerb::kSetTableScale:
      return true;
    default:
      return false;
  }
}

const char* MsdAnswerName(MsdSelector selector, MsdGetForm form, int axis) {
  static const char* const kNames[5][6] = {
      {"massesPos", "massesPosName", "massesPosMean", "massesPosStd", "massesPosNo", "massesPosId"},
      {"massesSpeeds", "massesSpeedsName", "massesSpeedsMean", "massesSpeedsStd", "massesSpeedsNo",
       "massesSpeedsId"},
      {"massesForces", "massesForcesName", "massesForcesMean", "massesForcesStd", "massesForcesNo",
       "massesForcesId"},
      {"linksLenghts", "linksLenghtsName", "linksLenghtsMean", "linksLenghtsStd", "linksLenghtsNo",
       "linksLenghtsId"},
      {"linksPos", "linksPosName", "linksPosMean", "linksPosStd", "linksPosNo", "linksPosId"}};
  if (form == MsdGetForm::kInfo) return selector == MsdSelector::kLinksPos ? "Link" : "Mass";
  if (form == MsdGetForm::kList) {
    if (selector == MsdSelector::kMassesForces) return "massesForcesL";
    static const char* const kAxes[] = {"massesPosXL", "massesPosYL", "massesPosZL"};
    return axis >= 0 && axis < 3 ? kAxes[axis] : "massesPosL";
  }
  return kNames[static_cast<int>(selector)][static_cast<int>(form)];
}

bool IsStructural(MsdVerb v) {
  switch (v) {
    case MsdVerb::kMass:
    case MsdVerb::kLink:
    case MsdVerb::kTangentialLink:
    case MsdVerb::kNormalLink:
    case MsdVerb::kDeleteMass:
    case MsdVerb::kDeleteLink:
    case MsdVerb::kSetFixed:
    case MsdVerb::kSetMobile:
    case MsdVerb::kSetGroundDamping:
    case MsdVerb::kSetMinLength:
    case MsdVerb::kSetMaxLength:
    case MsdVerb::kSetPower:
    case MsdVerb::kSetLinkKind:
    case MsdVerb::kSetMassName:
    case MsdVerb::kSetLinkName:
    case MsdVerb::kRestore:
    case MsdVerb::kClear:
      return true;
    default:
      return false;
  }
}

MsdMessage ParseMsdMessage(std::string_view verb, std::span<const MsdArg> args, int dims) {
  struct Simple {
    const char* verb;
    MsdVerb kind;
    char shape;  // 'm' masses + value, 'l' links + value, 'f' masses only
  };
  static const Simple kSimple[] = {
      {"setK", MsdVerb::kSetStiffness, 'l'},      {"setD", MsdVerb::kSetDamping, 'l'},
      {"setD2", MsdVerb::kSetGroundDamping, 'l'}, {"setL", MsdVerb::kSetRestLength, 'l'},
      {"setLMin", MsdVerb::kSetMinLength, 'l'},   {"setLMax", MsdVerb::kSetMaxLength, 'l'},
      {"setPow", MsdVerb::kSetPower, 'l'},        {"setM", MsdVerb::kSetMass, 'm'},
      {"setFixed", MsdVerb::kSetFixed, 'f'},      {"setMobile", MsdVerb::kSetMobile, 'f'},
      {"deleteMass", MsdVerb::kDeleteMass, 'f'},  {"deleteLink", MsdVerb::kDeleteLink, 'd'},
  };
  const Args a(verb, args);
  MsdMessage m;
  for (const Simple& s : kSimple) {
    if (verb != s.verb) continue;
    m.verb = s.kind;
    const bool link = s.shape == 'l' || s.shape == 'd';
    const bool value = s.shape == 'l' || s.shape == 'm';
    a.Expect(value ? 2 : 1, value ? 2 : 1,
             std::string(link ? "l" : "m") + (value ? " v" : "") + " (" +
                 std::to_string(value ? 2 : 1) + (value ? " arguments)" : " argument)"));
    m.target = a.Ref(0, link ? "l" : "m");
    if (value) m.value = a.Number(1, "v", s.kind == MsdVerb::kSetMaxLength);
    if (s.kind == MsdVerb::kSetMass && !(m.value > 0))
      Fail("v", "mass must be > 0, got " + a.Text(1));
    return m;
  }
  if (verb == "mass") {
    m.verb = MsdVerb::kMass;
    ParseMass(a, dims, m);
  } else if (verb == "setMassId" || verb == "setLinkId") {
    // msd's renaming: OLD NEW, OLD a creation number or a name (every element carrying it).
    const bool link = verb == "setLinkId";
    m.verb = link ? MsdVerb::kSetLinkName : MsdVerb::kSetMassName;
    a.Expect(2, 2, std::string(link ? "l" : "m") + " NAME (2 arguments)");
    m.target = a.Ref(0, link ? "l" : "m");
    m.name = a.Name(1);
  } else if (verb == "setLtab") {
    m.verb = MsdVerb::kSetTableScale;
    a.Expect(2, 2, "l v (2 arguments)");
    m.target = a.Ref(0, "l");
    m.value = a.Number(1, "v");
  } else if (verb == "massesPosL" || verb == "massesPosXL" || verb == "massesPosYL" ||
             verb == "massesPosZL" || verb == "massesForcesL") {
    m.verb = MsdVerb::kList;
    m.form = MsdGetForm::kList;
    m.selector = verb == "massesForcesL" ? MsdSelector::kMassesForces : MsdSelector::kMassesPos;
    m.axis = verb.size() == 11 ? a.Letter(verb[9], dims) : -1;  // massesPosXL
    a.Expect(0, 0, "no arguments");
  } else if (verb == "infosL") {
    m.verb = MsdVerb::kInfos;
    m.form = MsdGetForm::kInfo;
    a.Expect(0, 0, "no arguments");
  } else if (verb == "link" || verb == "iLink" || verb == "tLink" || verb == "nLink" ||
             verb == "sLink" || verb == "tabLink") {
    // sLink and tabLink are links of kind series and table: the verb of `link`, with its kind.
    // iLink is msd's interactor link, a plain link (msd keeps it for compatibility).
    m.verb = verb == "tLink"   ? MsdVerb::kTangentialLink
             : verb == "nLink" ? MsdVerb::kNormalLink
                               : MsdVerb::kLink;
    m.link.kind = verb == "link" || verb == "iLink" ? LinkKind::kPlain
                  : verb == "tLink"                 ? LinkKind::kTangential
                  : verb == "nLink"                 ? LinkKind::kNormal
                  : verb == "sLink"                 ? LinkKind::kSeries
                                                    : LinkKind::kTable;
    ParseLink(a, dims, m);
  } else if (verb == "undelete") {
    // undelete ID CREATION: the creation message of a deleted mass or link, made again with
    // its creation number ID at its place in the model's order (the editor's undo).
    a.Expect(2, args.size() < 2 ? 2 : args.size(), "ID mass|link|tLink|nLink|sLink|tabLink ...");
    const MsdRef id = a.Ref(0, "ID");
    if (id.id < 0) Fail("ID", "\'" + EchoToken(a.Text(0)) + "' is not a creation number");
    if (a.IsNumber(1)) Fail("undelete", "the second argument is a creation message");
    // Nesting is bounded before the recursion (docs/reliability.md): 10,000 nested undeletes
    // overflowed the stack.
    std::size_t depth = 1;
    while (2 * depth - 1 < args.size() && args[2 * depth - 1].text == "undelete") ++depth;
    if (depth > kMaxMsdNesting)
      Fail("undelete", "nested more than " + std::to_string(kMaxMsdNesting) + " deep");
    m = ParseMsdMessage(args[1].text, args.subspan(2), dims);
    if (!CreatesElements(m.verb)) Fail("undelete", "makes a mass or a link again");
    if (m.verb != MsdVerb::kMass && (m.target.id < 0 || m.second.id < 0))
      Fail("m1", "a link made again names its two masses by creation number");
    m.restoreId = id.id;
  } else if (verb.size() >= 4 &&
             (verb.starts_with("force") || verb.starts_with("pos") || verb.starts_with("speed"))) {
    const std::string_view stem = verb.substr(0, verb.size() - 1);
    const char letter = verb.back();
    if ((stem != "force" && stem != "pos" && stem != "speed") ||
        (letter != 'X' && letter != 'Y' && letter != 'Z' && letter != 'N'))
      Fail(EchoToken(verb), "unknown message");
    m.verb = stem == "force" ? MsdVerb::kForce
             : stem == "pos" ? MsdVerb::kPosition
                             : MsdVerb::kSpeed;
    const bool n = letter == 'N';
    a.Expect(n ? 3 : 2, n ? 3 : 2, n ? "DIM m v (3 arguments)" : "m v (2 arguments)");
    m.axis = n ? a.Dim(0, dims) : a.Letter(letter, dims);
    m.target = a.Ref(n ? 1 : 0, "m");
    m.value = a.Number(n ? 2 : 1, stem == "force" ? "f" : stem == "pos" ? "x" : "v");
  } else if (verb.size() == 4 && (verb.ends_with("min") || verb.ends_with("max")) &&
             (verb[0] == 'X' || verb[0] == 'Y' || verb[0] == 'Z' || verb[0] == 'N')) {
    m.verb = verb.ends_with("min") ? MsdVerb::kWallMin : MsdVerb::kWallMax;
    const bool n = verb[0] == 'N';
    a.Expect(n ? 2 : 1, n ? 2 : 1, n ? "DIM v (2 arguments)" : "v (1 argument)");
    m.axis = n ? a.Dim(0, dims) : a.Letter(verb[0], dims);
    m.value = a.Number(n ? 1 : 0, "v", true);
  } else if (verb == "setLinkKind") {
    m.verb = MsdVerb::kSetLinkKind;
    ParseSetLinkKind(a, dims, m);
  } else if (verb == "grabMass") {
    m.verb = MsdVerb::kGrabMass;
    ParseGrab(a, dims, m);
  } else if (verb == "bang" || verb == "reset" || verb == "restore") {
    // reset is msd's clear; restore (msdsynth's `reset` before issue 26) is back to the state
    // at load (docs/scenes.md, old beside new).
    m.verb = verb == "bang"    ? MsdVerb::kBang
             : verb == "reset" ? MsdVerb::kClear
                               : MsdVerb::kRestore;
    a.Expect(0, 0, "no arguments");
  } else if (verb == "get") {
    m.verb = MsdVerb::kGet;
    ParseGet(a, m);
  } else {
    Fail(EchoToken(verb), "unknown message");
  }
  return m;
}

void SplitWords(std::string_view text, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > start) out.push_back(text.substr(start, i - start));
  }
}

MsdMessage ParseMsdText(std::string_view text, int dims) {
  std::vector<std::string_view> words;
  SplitWords(text, words);
  if (words.empty()) Fail("message", "empty");
  std::vector<MsdArg> args(words.size() - 1);
  for (size_t i = 1; i < words.size(); ++i) args[i - 1].text = words[i];
  return ParseMsdMessage(words[0], args, dims);
}

}  // namespace msd
