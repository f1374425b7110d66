#include "host/terminal_command.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/integrator_names.h"

namespace msd::host {

namespace {

double Number(const std::string& verb, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(verb + ": '" + text + "' is not a number");
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << verb << ": " << text << " is not in " << lo << ".." << hi;
    throw std::invalid_argument(os.str());
  }
  return v;
}

// Every command, its arguments and what it does: `help`, `help CMD` and the unknown-command
// error come from here.
struct CommandHelp {
  const char* verb;
  const char* usage;
  const char* what;
};
constexpr CommandHelp kCommands[] = {
    {"cc", "cc NUMBER VALUE", "a MIDI control change to the scene (0..127 each)"},
    {"tonic", "tonic NOTE", "the tonic of the scale (a MIDI note, may be fractional)"},
    {"tickrate", "tickrate HZ", "the model's tick rate from the next tick (1..192000)"},
    {"integrator", "integrator NAME [SUBSTEPS]",
     "msd, centred, symplectic-euler, verlet or rk4, 1..64 substeps"},
    {"note", "note NOTE [VELOCITY]", "note on (velocity 1..127, default 100)"},
    {"off", "off NOTE", "note off"},
    {"grab", "grab X [Y [Z]]", "grab the model at a point"},
    {"move", "move X [Y [Z]]", "move the grabbed point"},
    {"release", "release", "let the grabbed mass go"},
    {"bang", "bang", "one tick now (the only ticks with --tick external)"},
    {"reset", "reset", "the model back to its state at load"},
    {"edit", "edit MESSAGE", "any msd message, e.g. edit setLMax chain 2"},
    {"preset", "preset NAME|FILE", "switch to another preset or scene file, crossfaded"},
    {"status", "status", "print the full status line"},
    {"help", "help [COMMAND]", "every command with its arguments, or one"},
    {"quit", "quit", "stop (also exit)"},
};

const CommandHelp* Find(const std::string& verb) {
  for (const CommandHelp& c : kCommands)
    if (verb == c.verb || (verb == "exit" && std::string(c.verb) == "quit")) return &c;
  return nullptr;
}

std::string Verbs() {
  std::string all;
  for (const CommandHelp& c : kCommands) all += (all.empty() ? "" : ", ") + std::string(c.verb);
  return all;
}

std::string Help(const std::vector<std::string>& w) {
  if (w.size() > 1) {
    const CommandHelp* c = Find(w[1]);
    if (!c) throw std::invalid_argument("help: unknown command '" + w[1] + "' (" + Verbs() + ")");
    return std::string(c->usage) + ": " + c->what;
  }
  std::string text = "commands (one a line; help COMMAND for one):";
  for (const CommandHelp& c : kCommands) text += "\n  " + std::string(c.usage) + ": " + c.what;
  return text;
}

// The one line a command that went through answers with.
std::string Answer(const TerminalCommand& c, const std::vector<std::string>& w) {
  std::string line = "ok:";
  for (const std::string& word : w) line += " " + word;
  using K = TerminalCommand::Kind;
  switch (c.kind) {
    case K::kNoteOn:
      return line + " (note on, velocity " + std::to_string(c.velocity) + ")";
    case K::kNoteOff:
      return line + " (note off)";
    case K::kPreset:
      return line + " (loading; it plays when ready)";
    case K::kEdit:
      return line + " (applied on the next tick)";
    case K::kQuit:
      return line + " (stopping)";
    default:
      return line;
  }
}

void Arity(const std::vector<std::string>& w, std::size_t lo, std::size_t hi, const char* usage) {
  if (w.size() - 1 < lo || w.size() - 1 > hi)
    throw std::invalid_argument(w[0] + ": usage: " + usage);
}

}  // namespace

TerminalCommand ParseTerminalCommand(const std::string& line) {
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  TerminalCommand c;
  if (w.empty()) return c;
  const std::string& verb = w[0];
  if (verb == "cc") {
    Arity(w, 2, 2, "cc NUMBER VALUE");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::ControlChange{static_cast<int>(Number(verb, w[1], 0, 127)),
                                          static_cast<float>(Number(verb, w[2], 0, 127))};
  } else if (verb == "tonic") {
    Arity(w, 1, 1, "tonic NOTE");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::SetTonic{static_cast<float>(Number(verb, w[1], 0, 127))};
  } else if (verb == "tickrate") {
    Arity(w, 1, 1, "tickrate HZ");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::SetTickRate{Number(verb, w[1], 1, 192000)};
  } else if (verb == "integrator") {
    Arity(w, 1, 2, "integrator NAME [SUBSTEPS]");
    const auto kind = ParseIntegrator(w[1]);
    if (!kind)
      throw std::invalid_argument("integrator: '" + w[1] +
                                  "' is not msd, centred, symplectic-euler, verlet or rk4");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::SetIntegrator{
        *kind, static_cast<int>(w.size() > 2 ? Number(verb, w[2], 1, 64) : 1)};
  } else if (verb == "note" || verb == "off") {
    Arity(w, 1, verb == "note" ? 2 : 1, verb == "note" ? "note NOTE [VELOCITY]" : "off NOTE");
    c.kind = verb == "note" ? TerminalCommand::Kind::kNoteOn : TerminalCommand::Kind::kNoteOff;
    c.note = static_cast<std::uint8_t>(Number(verb, w[1], 0, 127));
    c.velocity = w.size() > 2 ? static_cast<std::uint8_t>(Number(verb, w[2], 1, 127)) : 100;
  } else if (verb == "grab" || verb == "move") {
    Arity(w, 1, 3, "grab|move X [Y [Z]]");
    c.kind = TerminalCommand::Kind::kScene;
    SceneCommand::Point point;
    for (std::size_t i = 1; i < w.size(); ++i)
      point.at[i - 1] = static_cast<float>(Number(verb, w[i], -1e10, 1e10));
    if (verb == "grab")
      c.scene = SceneCommand::Grab{-1, point};
    else
      c.scene = SceneCommand::MoveGrab{point};
  } else if (verb == "release") {
    Arity(w, 0, 0, "release");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::Release{};
  } else if (verb == "bang") {
    Arity(w, 0, 0, "bang");
    c.kind = TerminalCommand::Kind::kScene;
    c.scene = SceneCommand::Bang{};
  } else if (verb == "reset") {
    // Ordered with the edits, so the player's copy of the model resets in the same place.
    Arity(w, 0, 0, "reset");
    c.kind = TerminalCommand::Kind::kEdit;
    c.edit = "restore";  // the terminal's reset: msd's `restore` (`reset` is msd's clear)
  } else if (verb == "preset") {
    Arity(w, 1, 1, "preset NAME|FILE");
    c.kind = TerminalCommand::Kind::kPreset;
    c.preset = w[1];
  } else if (verb == "edit") {
    // Any msd message for the running model (ScenePlayer::PrepareEdit checks it).
    if (w.size() < 2)
      throw std::invalid_argument("edit: takes an msd message, e.g. edit setLMax chain 2");
    c.kind = TerminalCommand::Kind::kEdit;
    for (std::size_t i = 1; i < w.size(); ++i) c.edit += (i > 1 ? " " : "") + w[i];
  } else if (verb == "status") {
    c.kind = TerminalCommand::Kind::kStatus;
  } else if (verb == "quit" || verb == "exit") {
    c.kind = TerminalCommand::Kind::kQuit;
  } else if (verb == "help") {
    Arity(w, 0, 1, "help [COMMAND]");
    c.kind = TerminalCommand::Kind::kHelp;
    c.text = Help(w);
    return c;
  } else {
    throw std::invalid_argument("unknown command '" + verb + "' (" + Verbs() +
                                "; help COMMAND gives its arguments)");
  }
  if (c.kind != TerminalCommand::Kind::kStatus) c.text = Answer(c, w);
  return c;
}

}  // namespace msd::host

namespace msd::host {

namespace {

std::string Ids(const std::vector<int>& ids) {
  std::string s;
  for (std::size_t i = 0; i < ids.size() && i < 4; ++i)
    s += (i ? "," : "") + std::to_string(ids[i]);
  if (ids.size() > 4) s += ",... (" + std::to_string(ids.size()) + ")";
  return s;
}

const char* Axis(int axis) {
  static const char* const kNames[] = {"x", "y", "z"};
  return axis >= 0 && axis < 3 ? kNames[axis] : "axis";
}

std::string KeyLine(const NoteBinding& b) {
  std::string line = "  keys " + std::to_string(b.low) + "-" + std::to_string(b.high) + ": ";
  const std::string axis = b.axisFromNote ? "the note's own axis" : Axis(b.axis);
  if (b.type == ExciterKind::kStrike)
    line += "strike mass " + Ids(b.masses) + " along " + axis;
  else if (b.type == ExciterKind::kPluck)
    line += "pluck mass " + Ids(b.masses) + " along " + axis;
  else
    line += "push mass " + Ids(b.masses) + " along " + axis;
  return line;
}

std::string CcLine(const CcBinding& b) {
  static const char* const kParams[] = {"K", "D", "L0", "tonic"};
  const std::string cc = b.cc == kPitchBendCc    ? "pitch bend"
                         : b.cc == kAftertouchCc ? "aftertouch"
                                                 : "CC " + std::to_string(b.cc);
  std::ostringstream os;
  os << "  " << cc << ": " << kParams[static_cast<int>(b.param)];
  if (b.param != CcParam::kTonic) os << " of links " << Ids(b.links);
  os << ", " << b.outMin << " .. " << b.outMax;
  return os.str();
}

}  // namespace

std::string SceneBanner(const SceneDef& def) {
  std::string text = "msdsynth: play: " + (def.name.empty() ? def.file : def.name) + " binds:";
  for (const NoteBinding& b : def.notes) text += "\n" + KeyLine(b);
  for (const CcBinding& b : def.ccs) text += "\n" + CcLine(b);
  if (def.notes.empty() && def.ccs.empty()) text += "\n  no keys and no CCs";
  text += "\n  commands: " + Verbs() + " (type help, or help COMMAND)";
  return text;
}

}  // namespace msd::host
