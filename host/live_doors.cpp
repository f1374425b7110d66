// The doors of a live session: the terminal, OSC and the window (host/live_doors.h).
#include "host/live_doors.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <string>

#include "host/audio_stream.h"
#include "host/live_session.h"
#include "host/snapshot_feed.h"
#include "host/terminal_command.h"
#include "instruments/edit/command_gate.h"

namespace msd::host {

// ---- LineReader ----------------------------------------------------------------------------

std::optional<std::string> LineReader::Poll() {
  if (auto l = TakeLine()) return l;
  if (eof_) return std::nullopt;
  pollfd p{0, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return std::nullopt;
  char buf[512];
  const ssize_t n = read(0, buf, sizeof buf);
  if (n <= 0) {
    if (n == 0 || errno != EINTR) eof_ = true;
    return std::nullopt;
  }
  pending_.append(buf, static_cast<std::size_t>(n));
  return TakeLine();
}

std::optional<std::string> LineReader::TakeLine() {
  const auto nl = pending_.find('\n');
  if (nl == std::string::npos) return std::nullopt;
  std::string line = pending_.substr(0, nl);
  pending_.erase(0, nl + 1);
  return line;
}

// ---- TerminalDoor --------------------------------------------------------------------------

TerminalDoor::TerminalDoor(SessionControl& session, SpscQueue<HostMidiEvent>& midi, bool tty,
                           bool statusInPlace)
    : session_(session), midi_(midi), tty_(tty), statusInPlace_(statusInPlace) {}

std::int64_t TerminalDoor::DueNs() const {
  return lines_.HasLine() ? 0 : kNotDue;  // a whole line waiting: at once
}

void TerminalDoor::Poll() {
  const std::optional<std::string> line = lines_.Poll();
  if (!line) return;
  try {
    const TerminalCommand c = ParseTerminalCommand(*line);
    const std::string why = Run(c);
    const std::string& answer = why.empty() ? c.text : why;  // every command answers
    if (!answer.empty()) std::fprintf(stderr, "%s%s\n", statusInPlace_ ? "\n" : "", answer.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s%s\n", tty_ ? "\n" : "", e.what());
  }
}

std::string TerminalDoor::Run(const TerminalCommand& c) {
  using K = TerminalCommand::Kind;
  switch (c.kind) {
    case K::kScene:
      return session_.Gate().Scene(c.scene);
    case K::kEdit:
      // Resolved and compiled here, on the player's copy of the model; the callback only runs
      // the ops and swaps the plan in (CommandGate::Edit, ScenePlayer::PrepareEdit).
      return session_.Gate().Edit(c.edit);
    case K::kNoteOn:
    case K::kNoteOff:
      Note(c);
      break;
    case K::kPreset:
      session_.SwitchPreset(c.preset);
      break;
    case K::kStatus:
      std::fprintf(stderr, "%s\n", session_.StatusText().c_str());
      break;
    case K::kQuit:
      session_.Stop("quit");
      break;
    case K::kNone:
    case K::kHelp:
      break;
  }
  return "";
}

void TerminalDoor::Note(const TerminalCommand& c) {
  HostMidiEvent e;
  e.arrivalNs = SteadyNowNs();
  e.status = c.kind == TerminalCommand::Kind::kNoteOn ? 0x90 : 0x80;
  e.data1 = c.note;
  e.data2 = c.kind == TerminalCommand::Kind::kNoteOn ? c.velocity : 0;
  midi_.TryPush(e);
}

// ---- WindowDoor ----------------------------------------------------------------------------

WindowDoor::WindowDoor(LiveFrontEnd& frontEnd, AudioEngine& engine, SnapshotFeed& feed,
                       SessionControl& session)
    : frontEnd_(frontEnd), engine_(engine), feed_(feed), session_(session) {
  try {
    frontEnd_.Open(engine_, feed_, session_.Gate());
  } catch (const std::exception& e) {
    throw HostError(std::string("--gui: ") + e.what());
  }
}

void WindowDoor::Poll() {
  if (!frontEnd_.Frame(engine_.ReadStatus())) session_.Stop("window closed");
}

void WindowDoor::Finish(double wallSeconds) {
  frontEnd_.Finish(engine_.ReadStatus());
  std::fprintf(stderr, "msdsynth: play: gui: %llu frames drawn, %.1f fps, %llu snapshots\n",
               (unsigned long long)frontEnd_.Frames(),
               frontEnd_.Frames() / std::max(wallSeconds, 1e-3),
               (unsigned long long)feed_.Published());
}

}  // namespace msd::host
