#include "host/osc_request.h"

#include <cmath>
#include <string>
#include <vector>

#include "engine/integrator_names.h"
#include "host/osc_stream.h"

namespace msd::host {

namespace {

// Errors quote at most 80 bytes of what they refuse (EchoToken): a 60 KB address was echoed
// whole.
constexpr std::size_t kMaxPresetBytes = 4096;  // PATH_MAX

[[noreturn]] void Refuse(std::string_view path, const std::string& problem) {
  throw OscError(EchoToken(path) + ": " + problem);
}

bool IsNumberTag(char t) {
  return t == 'i' || t == 'h' || t == 'f' || t == 'd';
}
bool IsTextTag(char t) {
  return t == 's' || t == 'S';
}

// The number of argument i, in lo..hi (NaN and text refused).
double Number(std::string_view path, std::span<const OscArg> args, std::size_t i, double lo,
              double hi) {
  const OscArg& a = args[i];
  if (!IsNumberTag(a.type))
    Refuse(path, "argument " + std::to_string(i + 1) + " is '" + std::string(1, a.type) +
                     "', not a number (i or f)");
  if (!std::isfinite(a.number))
    Refuse(path, "argument " + std::to_string(i + 1) + " is not a finite number");
  if (a.number < lo || a.number > hi)
    Refuse(path, "argument " + std::to_string(i + 1) + " is not in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return a.number;
}

void Arity(std::string_view path, std::span<const OscArg> args, std::size_t lo, std::size_t hi,
           const char* usage) {
  if (args.size() < lo || args.size() > hi) Refuse(path, std::string("usage: ") + usage);
}

OscRequest ParseMsd(std::string_view path, std::string_view verb, std::span<const OscArg> args,
                    int dims) {
  std::vector<MsdArg> words;
  words.reserve(args.size());
  for (std::size_t i = 0; i < args.size(); ++i) {
    const OscArg& a = args[i];
    if (IsNumberTag(a.type)) {
      if (!std::isfinite(a.number))
        Refuse(path, "argument " + std::to_string(i + 1) + " is not a finite number");
      words.push_back(MsdArg{{}, a.number, true});
    } else if (IsTextTag(a.type)) {
      words.push_back(MsdArg{a.text, 0, false});
    } else {
      Refuse(path, "argument " + std::to_string(i + 1) + " has type '" + std::string(1, a.type) +
                       "' (msd messages take i, f or s)");
    }
  }
  OscRequest r;
  // Before issue 26, `/msd/get ,s massesPosL` (an L form alone) asked for every element, name
  // first: msd's `get massesPosName`, which it now is (answered /msd/massesPosName).
  std::string selector;
  if (verb == "get" && words.size() == 1 && !words[0].isNumber && words[0].text.size() > 1 &&
      words[0].text.back() == 'L' && !words[0].text.starts_with("infos")) {
    selector = std::string(words[0].text.substr(0, words[0].text.size() - 1)) + "Name";
    words[0].text = selector;
  }
  try {
    r.msd = ParseMsdMessage(verb, words, dims);
  } catch (const ScriptError& e) {
    Refuse(path, e.what());
  }
  if (r.msd.verb == MsdVerb::kGet || r.msd.verb == MsdVerb::kList ||
      r.msd.verb == MsdVerb::kInfos) {
    // msd's forms, as in scripts and the Pd objects (docs/osc.md): `get massesPos 3 5` is
    // masses 3 and 5 (it was the range 3..5 before issue 26), answered in one bundle.
    r.kind = OscRequest::Kind::kGet;
    if (r.msd.elements.size() > static_cast<std::size_t>(kMaxOscQueryParts))
      Refuse(path, "get takes at most " + std::to_string(kMaxOscQueryParts) +
                       " elements over OSC (one bundle)");
  } else if (r.msd.verb == MsdVerb::kBang) {
    r.kind = OscRequest::Kind::kScene;
    r.scene = SceneCommand::Bang{};
  }
  return r;
}

}  // namespace

OscRequest ParseOscRequest(std::string_view path, std::span<const OscArg> args, int dims) {
  OscRequest r;
  r.kind = OscRequest::Kind::kScene;
  constexpr std::string_view kMsdPrefix = "/msd/";
  if (path.starts_with(kMsdPrefix) && path.size() > kMsdPrefix.size())
    return ParseMsd(path, path.substr(kMsdPrefix.size()), args, dims);
  if (path == "/note") {
    Arity(path, args, 2, 2, "/note NOTE VELOCITY");
    r.kind = OscRequest::Kind::kNote;
    r.note = static_cast<int>(Number(path, args, 0, 0, 127));
    r.velocity = static_cast<int>(Number(path, args, 1, 0, 127));
  } else if (path == "/cc") {
    Arity(path, args, 2, 2, "/cc CC VALUE");
    r.scene = SceneCommand::ControlChange{static_cast<int>(Number(path, args, 0, 0, 127)),
                                          static_cast<float>(Number(path, args, 1, 0, 127))};
  } else if (path == "/tonic") {
    Arity(path, args, 1, 1, "/tonic NOTE");
    r.scene = SceneCommand::SetTonic{static_cast<float>(Number(path, args, 0, 0, 127))};
  } else if (path == "/tickrate") {
    Arity(path, args, 1, 1, "/tickrate HZ");
    r.scene = SceneCommand::SetTickRate{Number(path, args, 0, 1, 192000)};
  } else if (path == "/integrator") {
    Arity(path, args, 1, 2, "/integrator NAME [SUBSTEPS]");
    if (!IsTextTag(args[0].type)) Refuse(path, "argument 1 must be a name (s)");
    const auto kind = ParseIntegrator(std::string(args[0].text));
    if (!kind)
      Refuse(path, "'" + EchoToken(args[0].text) +
                       "' is not msd, centred, symplectic-euler, verlet or rk4");
    r.scene = SceneCommand::SetIntegrator{
        *kind, args.size() > 1 ? static_cast<int>(Number(path, args, 1, 1, 64)) : 1};
  } else if (path == "/preset") {
    Arity(path, args, 1, 1, "/preset NAME_OR_PATH");
    if (!IsTextTag(args[0].type)) Refuse(path, "argument 1 must be a name or path (s)");
    if (args[0].text.size() > kMaxPresetBytes)
      Refuse(path, "'" + EchoToken(args[0].text) + "' is longer than " +
                       std::to_string(kMaxPresetBytes) + " bytes (a file name's limit)");
    r.kind = OscRequest::Kind::kPreset;
    r.preset = std::string(args[0].text);
  } else {
    Refuse(path,
           "unknown address (/msd/<verb>, /note, /cc, /tonic, /tickrate, /integrator, "
           "/preset)");
  }
  return r;
}

}  // namespace msd::host
