#include "host/midi_input.h"

#include <RtMidi.h>

#include <algorithm>
#include <cctype>

#include "host/audio_engine.h"
#include "host/audio_stream.h"  // HostError

namespace msd::host {

namespace {

RtMidi::Api MidiApiByName(const std::string& name) {
  const RtMidi::Api api = RtMidi::getCompiledApiByName(name);
  if (api == RtMidi::UNSPECIFIED || api == RtMidi::RTMIDI_DUMMY) {
    std::string have;
    for (const auto& n : CompiledMidiApis()) have += (have.empty() ? "" : ", ") + n;
    throw HostError("MIDI API '" + name + "' is not available (this build has: " + have + ")");
  }
  return api;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::vector<std::string> CompiledMidiApis() {
  std::vector<RtMidi::Api> apis;
  RtMidi::getCompiledApi(apis);
  std::vector<std::string> names;
  for (auto a : apis)
    if (a != RtMidi::RTMIDI_DUMMY) names.push_back(RtMidi::getApiName(a));
  return names;
}

std::vector<std::string> ListMidiInputs(const std::string& api) {
  try {
    RtMidiIn in(MidiApiByName(api), "msdsynth-devices");
    std::vector<std::string> names;
    for (unsigned i = 0; i < in.getPortCount(); ++i) names.push_back(in.getPortName(i));
    return names;
  } catch (const RtMidiError& e) {
    throw HostError("cannot open the " + api + " MIDI API: " + e.getMessage());
  }
}

void MidiInputs::OnMessage(double /*deltaSeconds*/, std::vector<unsigned char>* message,
                           void* user) {
  // RtMidi's input thread (ALSA sequencer thread or JACK process thread).
  Port& port = *static_cast<Port*>(user);
  const std::int64_t now = SteadyNowNs();
  const std::size_t size = message->size();
  if (size == 0) return;
  const std::uint8_t status = (*message)[0];
  const int length = ChannelMessageLength(status);
  if (length == 0 || static_cast<int>(size) < length) {
    port.ignored.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  HostMidiEvent e;
  e.arrivalNs = now;
  e.status = status;
  e.data1 = length > 1 ? (*message)[1] : 0;
  e.data2 = length > 2 ? (*message)[2] : 0;
  port.queue->TryPush(e);  // a full queue counts the drop
}

void MidiInputs::OnError(int /*type*/, const std::string& /*text*/, void* user) {
  static_cast<Port*>(user)->errors.fetch_add(1, std::memory_order_relaxed);
}

MidiInputs::Port& MidiInputs::Open(const MidiInputOptions& options, AudioEngine& engine) {
  auto port = std::make_unique<Port>();
  // RtMidi's own queue is unused: with a callback every message comes to OnMessage.
  port->in = std::make_unique<RtMidiIn>(MidiApiByName(options.api), options.clientName);
  port->queue = &engine.AddMidiSource();
  port->in->setErrorCallback([](RtMidiError::Type type, const std::string& text,
                                void* user) { OnError(static_cast<int>(type), text, user); },
                             port.get());
  port->in->ignoreTypes(true, true, true);
  port->in->setCallback(&MidiInputs::OnMessage, port.get());
  ports_.push_back(std::move(port));
  return *ports_.back();
}

MidiInputs::MidiInputs(const MidiInputOptions& options, AudioEngine& engine) {
  try {
    std::vector<std::string> names = ListMidiInputs(options.api);
    // Never connect to ourselves (an earlier msdsynth or our own virtual port).
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) {
                                 return Lower(n).find(Lower(options.clientName)) !=
                                        std::string::npos;
                               }),
                names.end());
    std::vector<unsigned> chosen;
    if (options.select != "none") {
      for (unsigned i = 0; i < names.size(); ++i)
        if (options.select == "all" ||
            Lower(names[i]).find(Lower(options.select)) != std::string::npos)
          chosen.push_back(i);
      if (chosen.empty() && options.select != "all") {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : "; ") + n;
        throw HostError("no MIDI input port matches '" + options.select + "' on " + options.api +
                        " (ports: " + (list.empty() ? "none" : list) + ")");
      }
    }
    Port& v = Open(options, engine);
    v.in->openVirtualPort(options.virtualPortName);
    described_.push_back("virtual port " + options.clientName + ":" + options.virtualPortName);
    for (unsigned i : chosen) {
      Port& p = Open(options, engine);
      // Port numbers can shift when devices come and go: find it again by name.
      unsigned index = i;
      for (unsigned k = 0; k < p.in->getPortCount(); ++k)
        if (p.in->getPortName(k) == names[i]) index = k;
      p.in->openPort(index, "in_" + std::to_string(described_.size()));
      described_.push_back("connected from " + names[i]);
    }
  } catch (const RtMidiError& e) {
    throw HostError("MIDI input on " + options.api + ": " + e.getMessage());
  }
}

MidiInputs::~MidiInputs() {
  for (auto& p : ports_) {
    try {
      p->in->cancelCallback();
      p->in->closePort();
    } catch (const RtMidiError&) {
    }
  }
}

std::uint64_t MidiInputs::Ignored() const {
  std::uint64_t n = 0;
  for (const auto& p : ports_) n += p->ignored.load(std::memory_order_relaxed);
  return n;
}

std::uint64_t MidiInputs::Errors() const {
  std::uint64_t n = 0;
  for (const auto& p : ports_) n += p->errors.load(std::memory_order_relaxed);
  return n;
}

}  // namespace msd::host
