// The doors of a live session (issue 25, docs/design.md "The session, the gate and the doors"):
// each turns one input into calls on the session's one CommandGate
// (instruments/edit/command_gate.h), which holds the tick budget's checks and the prepare ->
// post -> cancel transaction. The session's loop waits on the doors' descriptors, then polls
// each door; a door never blocks. All on the control thread. A new door is a class here and a
// line in LiveSession (host/live_session.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "host/host_midi.h"
#include "host/osc_receiver.h"
#include "host/spsc_queue.h"

namespace msd {
class CommandGate;
struct SceneDef;
}  // namespace msd

namespace msd::host {

class AudioEngine;
class LiveFrontEnd;
class OscSender;
class OscStream;
class OscTimedPool;
class SnapshotFeed;
struct LiveOptions;
struct OscRequest;
struct TerminalCommand;

// What a door may ask of its session (LiveSession implements it).
class SessionControl {
 public:
  virtual ~SessionControl() = default;
  virtual CommandGate& Gate() = 0;  // the live player's, through every preset switch
  // A new preset, built now off the audio thread, handed over at the top of the next loop.
  virtual void SwitchPreset(const std::string& name) = 0;
  virtual void Stop(const std::string& reason) = 0;
  virtual std::string StatusText() const = 0;  // `status`: the engine's line (and OSC's)
};

class LiveDoor {
 public:
  static constexpr std::int64_t kNotDue = INT64_MAX;
  virtual ~LiveDoor() = default;
  virtual int Fd() const { return -1; }  // a descriptor the loop waits on; -1: none
  // The steady time (SteadyNowNs) by which it must be polled again; kNotDue: when its Fd is.
  virtual std::int64_t DueNs() const { return kNotDue; }
  // True when Poll paces the loop itself (the window's frames): the loop then does not wait.
  virtual bool Paces() const { return false; }
  virtual void Poll() = 0;  // never blocks
};

// Reads whole lines from stdin without ever blocking.
class LineReader {
 public:
  std::optional<std::string> Poll();  // a complete line when there is one
  bool HasLine() const { return pending_.find('\n') != std::string::npos; }
  bool Eof() const { return eof_; }

 private:
  std::optional<std::string> TakeLine();
  std::string pending_;
  bool eof_ = false;
};

// The terminal: one line a poll (host/terminal_command.h), each answered on stderr.
class TerminalDoor : public LiveDoor {
 public:
  // `midi`: the engine's queue for `note`/`off`; `statusInPlace`: the status line is drawn in
  // place, so an answer starts on a line of its own.
  TerminalDoor(SessionControl& session, SpscQueue<HostMidiEvent>& midi, bool tty,
               bool statusInPlace);
  int Fd() const override { return lines_.Eof() ? -1 : 0; }
  std::int64_t DueNs() const override;
  void Poll() override;

 private:
  std::string Run(const TerminalCommand& c);  // "": done (c.text answers); else why not
  void Note(const TerminalCommand& c);

  SessionControl& session_;
  SpscQueue<HostMidiEvent>& midi_;
  bool tty_, statusInPlace_;
  LineReader lines_;
};

// OSC (docs/osc.md): the input socket, the stream ring of answers and frames, its sender thread,
// and the pool of timed bundles' messages. Made before the first player (whose ticks feed its
// stream); Connect once the session's engine exists.
class OscDoor : public LiveDoor {
 public:
  // Opens the socket and starts the sender. Throws HostError when either cannot.
  OscDoor(const LiveOptions& options, const SceneDef& def, int sampleRate, int bufferFrames);
  ~OscDoor() override;
  void Connect(SessionControl& session, SpscQueue<HostMidiEvent>& midi);
  OscStream& Stream() { return *stream_; }
  int Fd() const override { return receiver_->Fd(); }
  std::int64_t DueNs() const override;
  void Poll() override;
  void Stop();  // the sender sends what is left and joins
  std::string StatusText() const;

 private:
  void Arrive(const OscIncoming& in);                     // at once, or held for its time
  void Apply(const OscIncoming& in, std::int64_t dueNs);  // dueNs < 0: not timed
  std::string Post(const OscRequest& r, const OscIncoming& in, std::int64_t dueNs);
  std::string PostMsd(const OscRequest& r, std::int64_t atSample, std::int64_t dueNs);
  std::string PostNote(const OscRequest& r, std::int64_t dueNs);
  std::string PostQuery(const OscRequest& r, const OscIncoming& in);
  void Refuse(const OscReply& from, const std::string& text);

  std::unique_ptr<OscReceiver> receiver_;
  std::unique_ptr<OscStream> stream_;
  std::unique_ptr<OscSender> sender_;
  std::unique_ptr<OscTimedPool> pool_;  // future bundles' messages
  std::int64_t leadNs_;                 // how long before its time an exact message leaves
  SessionControl* session_ = nullptr;
  SpscQueue<HostMidiEvent>* midi_ = nullptr;  // /note
  std::uint64_t accepted_ = 0, refused_ = 0;
};

// The window (app/gui, through LiveFrontEnd): its editor and panel post through the gate
// themselves (app/gui/editor.cpp); the door opens it and draws a frame a poll.
class WindowDoor : public LiveDoor {
 public:
  // Throws HostError "--gui: why" when the window cannot open.
  WindowDoor(LiveFrontEnd& frontEnd, AudioEngine& engine, SnapshotFeed& feed,
             SessionControl& session);
  bool Paces() const override { return true; }
  void Poll() override;
  void Finish(double wallSeconds);  // the window's last frame and its counts

 private:
  LiveFrontEnd& frontEnd_;
  AudioEngine& engine_;
  SnapshotFeed& feed_;
  SessionControl& session_;
};

}  // namespace msd::host
