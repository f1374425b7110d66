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
    c.edit = "reset";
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
  } else {
    throw std::invalid_argument(
        "unknown command '" + verb +
        "' (cc, tonic, tickrate, integrator, note, off, grab, move, release, bang, reset, "
        "edit, preset, status, quit)");
  }
  return c;
}

}  // namespace msd::host
