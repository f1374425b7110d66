// The OSC door of a live session (host/live_doors.h, docs/osc.md): each message parsed, resolved
// on the player's copy and posted through the gate, all on the control thread (the one producer
// of the command queue and of the edits).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "host/audio_stream.h"
#include "host/live_doors.h"
#include "host/live_session.h"
#include "host/osc_clock.h"
#include "host/osc_request.h"
#include "host/osc_sender.h"
#include "host/osc_stream.h"
#include "host/osc_timed_pool.h"
#include "instruments/edit/command_gate.h"
#include "instruments/scene/scene.h"

namespace msd::host {

namespace {

// How long before its time a timed msd message leaves the pool, beyond two blocks: room for
// the loop's wake-up, so that the audio thread has it before the block of its sample.
constexpr std::int64_t kOscPoolLeadNs = 30'000'000;
constexpr int kOscPoolSlots = 1024;

// What the stream holds: the scene's [osc]/[[osc]] entries, or massesPos of every mass.
std::vector<OscSelection> StreamEntries(const SceneDef& def, std::vector<std::string>& addresses) {
  std::vector<OscSelection> entries;
  for (const OscEntryDef& e : def.osc) {
    OscSelection sel;
    sel.entry = static_cast<std::int16_t>(addresses.size());
    addresses.push_back(e.address);
    sel.descriptor = e.descriptor;
    sel.source = e.source;
    sel.selector = e.selector;
    // Named as msd names `get SEL`'s answers: every element SEL (by name, the L form, SELName);
    // a selection of creation numbers SELNo (by name SELId).
    sel.form = e.byName ? MsdGetForm::kName : MsdGetForm::kEach;
    if (e.ids.empty()) {
      entries.push_back(sel);
      continue;
    }
    sel.form = e.byName ? MsdGetForm::kId : MsdGetForm::kNo;
    for (int id : e.ids) {
      sel.target = {MsdTarget::Kind::kId, id, -1, 0};
      entries.push_back(sel);
    }
  }
  if (entries.empty()) entries.push_back(OscSelection{});
  return entries;
}

}  // namespace

OscDoor::OscDoor(const LiveOptions& o, const SceneDef& def, int sampleRate, int bufferFrames)
    : receiver_(std::make_unique<OscReceiver>(o.oscBind, o.oscIn)),
      leadNs_(static_cast<std::int64_t>(2e9 * bufferFrames / sampleRate) + kOscPoolLeadNs) {
  // Room for large scenes: 64 frames of 8192 answers, fixed before the audio thread starts.
  const int dims = std::max(1, def.dims);
  std::vector<std::string> addresses;
  std::vector<OscSelection> entries = StreamEntries(def, addresses);
  const int every = o.oscEvery > 0 ? o.oscEvery : def.oscEvery;  // the flag wins
  stream_ = std::make_unique<OscStream>(64, 8192, 8192 * dims, std::move(entries), every,
                                        std::move(addresses));
  pool_ = std::make_unique<OscTimedPool>(kOscPoolSlots);
  sender_ = std::make_unique<OscSender>(*stream_, o.oscOut);
}

OscDoor::~OscDoor() = default;

void OscDoor::Connect(SessionControl& session, SpscQueue<HostMidiEvent>& midi) {
  session_ = &session;
  midi_ = &midi;
}

std::int64_t OscDoor::DueNs() const {
  const std::int64_t next = pool_->NextReleaseNs();
  return next == OscTimedPool::kEmpty ? kNotDue : next;
}

void OscDoor::Poll() {
  receiver_->Drain([this](const OscIncoming& in) { Arrive(in); },
                   [this](const OscReply& from, const std::string& why) { Refuse(from, why); });
  pool_->Release(SteadyNowNs(),
                 [this](const OscIncoming& in, std::int64_t dueNs) { Apply(in, dueNs); });
}

void OscDoor::Stop() {
  sender_->Stop();
}

// A message as it arrives: at once, or held in the pool when its bundle's time lies ahead
// (checked now, so a bad message is answered now; resolved when it leaves the pool).
void OscDoor::Arrive(const OscIncoming& in) {
  if (in.timetag <= OscClock::kImmediately) return Apply(in, -1);
  const std::int64_t dueNs = stream_->Clock().SteadyNsOf(in.timetag);
  if (dueNs <= SteadyNowNs()) return Apply(in, dueNs);  // late: at once
  try {
    const OscRequest r = ParseOscRequest(in.path, in.args, session_->Gate().Player().Dims());
    const bool exact = r.kind == OscRequest::Kind::kMsd || r.kind == OscRequest::Kind::kScene;
    const auto held = pool_->Hold(in, dueNs, exact ? dueNs - leadNs_ : dueNs, SteadyNowNs());
    if (held != OscTimedPool::HoldResult::kHeld)
      Refuse(in.from, std::string(in.path) + ": " + pool_->Refusal(held));
  } catch (const std::exception& e) {
    Refuse(in.from, e.what());
  }
}

// One message. `dueNs` >= 0: a timed bundle's message whose time has come (or nearly): msd
// messages and scene commands are stamped with the sample its time names (the audio thread
// applies them on the first tick at or after it), a note carries that time as its arrival.
void OscDoor::Apply(const OscIncoming& in, std::int64_t dueNs) {
  try {
    const OscRequest r = ParseOscRequest(in.path, in.args, session_->Gate().Player().Dims());
    if (const std::string why = Post(r, in, dueNs); !why.empty())
      Refuse(in.from, std::string(in.path) + ": " + why);
    else
      ++accepted_;
  } catch (const std::exception& e) {
    Refuse(in.from, e.what());
  }
}

// "" when posted; else why not (a queue that had no room: "... queue full").
std::string OscDoor::Post(const OscRequest& r, const OscIncoming& in, std::int64_t dueNs) {
  const bool timed = dueNs >= 0 && stream_->Clock().Anchored();
  const std::int64_t atSample = timed ? stream_->Clock().SampleAt(dueNs) : -1;
  using K = OscRequest::Kind;
  switch (r.kind) {
    case K::kMsd:
      return PostMsd(r, atSample, dueNs);
    case K::kScene:
      return session_->Gate().Scene(r.scene, atSample);
    case K::kNote:
      return PostNote(r, dueNs);
    case K::kPreset:
      session_->SwitchPreset(r.preset);
      return "";
    case K::kGet:
      return PostQuery(r, in);
    default:
      return "";
  }
}

std::string OscDoor::PostMsd(const OscRequest& r, std::int64_t atSample, std::int64_t dueNs) {
  if ((r.msd.verb == MsdVerb::kRestore || r.msd.verb == MsdVerb::kClear) && dueNs < 0)
    pool_->Clear();  // and what it held
  return session_->Gate().Message(r.msd, atSample);
}

std::string OscDoor::PostNote(const OscRequest& r, std::int64_t dueNs) {
  HostMidiEvent e;
  e.arrivalNs = dueNs >= 0 ? dueNs : SteadyNowNs();
  e.status = r.velocity > 0 ? 0x90 : 0x80;
  e.data1 = static_cast<std::uint8_t>(r.note);
  e.data2 = static_cast<std::uint8_t>(r.velocity);
  return midi_->TryPush(e) ? "" : "MIDI queue full";
}

std::string OscDoor::PostQuery(const OscRequest& r, const OscIncoming& in) {
  OscQuery q;
  for (const MsdOp& op : session_->Gate().Player().ResolveAnswers(r.msd)) {  // throws: no name
    OscSelection& w = q.what[static_cast<std::size_t>(q.count++)];
    w.verb = op.verb;
    w.selector = op.selector;
    w.form = op.form;
    w.axis = static_cast<std::int8_t>(op.axis);
    w.target = op.target;
  }
  q.reply = in.from;
  return stream_->PostQuery(q) ? "" : "query queue full";
}

void OscDoor::Refuse(const OscReply& from, const std::string& text) {
  ++refused_;
  const bool out = !sender_->OutHost().empty();
  SendOscErrorTo(out ? sender_->OutHost().c_str() : from.host,
                 out ? sender_->OutPort().c_str() : from.port, text);
}

std::string OscDoor::StatusText() const {
  const OscStreamCounters c = stream_->Counters();
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "osc in %llu accepted %llu refused (%llu datagrams); out %llu bundles, %llu frames dropped, "
      "%llu truncated; timed %llu held %llu overflow; clock anchored %llu",
      (unsigned long long)accepted_, (unsigned long long)refused_,
      (unsigned long long)receiver_->Datagrams(), (unsigned long long)sender_->BundlesSent(),
      (unsigned long long)(c.framesDropped + c.queriesDropped),
      (unsigned long long)c.framesTruncated, (unsigned long long)pool_->HeldTotal(),
      (unsigned long long)pool_->Overflow(), (unsigned long long)stream_->Clock().Reanchors());
  return buf;
}

}  // namespace msd::host
