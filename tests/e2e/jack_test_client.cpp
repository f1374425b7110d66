// The end-to-end test client: a JACK client that sends MIDI to msdsynth's input port at known
// frame times, and optionally captures msdsynth's output to measure MIDI-in to sound-out
// latency. Times are JACK frames: each event is written at its exact offset in the cycle that
// holds its frame (jack_last_frame_time + offset).
//
//   jack_test_client --to PORT --notes "T:NOTE:VEL:DUR,..."     (T, DUR in seconds)
//   jack_test_client --to PORT --flood RATE --seconds S
//   jack_test_client --to PORT --latency N --capture PORT [--period S] [--note N]
//                    [--osc-to UDP_PORT]   (the notes as OSC /note messages instead of MIDI)
//   jack_test_client --to loopback ...   sends to its own MIDI input (a control run without
//                                        msdsynth: are there xruns on this machine anyway?)
//
// Prints "sent N", "write_failures N", "xruns N" (server xruns while it ran), and in latency
// mode one "latency_frames N" per note and "latency_median_frames" / "latency_median_ms".
#include <arpa/inet.h>
#include <jack/jack.h>
#include <jack/midiport.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

struct Event {
  jack_nframes_t frame;  // absolute JACK frame (relative to start until the first cycle)
  unsigned char bytes[3];
};

struct State {
  jack_client_t* client = nullptr;
  jack_port_t* out = nullptr;
  jack_port_t* in = nullptr;
  jack_port_t* loop = nullptr;  // --to loopback: our own MIDI input
  std::atomic<std::size_t> looped{0};
  std::vector<Event> events;           // sorted; relative frames until started
  std::vector<jack_nframes_t> onsets;  // latency mode: the note-on frames
  std::vector<long> latency;           // latency mode: frames from note-on to sound, -1: none
  std::atomic<bool> armed{false};      // set once the connections exist
  std::atomic<bool> started{false};    // the first armed cycle fixed the schedule
  jack_nframes_t start = 0;
  std::size_t next = 0;
  std::atomic<std::size_t> sent{0};
  std::atomic<std::size_t> failures{0};
  std::atomic<int> xruns{0};
  std::size_t nextOnset = 0;
  jack_nframes_t quietSince = 0;  // frame of the last sample above the threshold, + 1
  float threshold = 1e-4f;        // -80 dBFS
  // --osc-to PORT: notes go out as OSC /note ,ii NOTE VELOCITY datagrams to 127.0.0.1:PORT,
  // sent from this callback when their frame's cycle comes; the onset is the JACK frame
  // (jack_frame_time) just after the send. A test client: a syscall here is acceptable.
  int oscFd = -1;
  sockaddr_in oscTo{};
  std::size_t oscOnset = 0;
};

// One /note ,ii datagram: the address, the type tags and two big-endian int32.
std::size_t OscNote(unsigned char note, unsigned char velocity, char* out) {
  std::memset(out, 0, 20);
  std::memcpy(out, "/note", 5);       // 8 bytes with its padding
  std::memcpy(out + 8, ",ii", 3);     // 4 bytes
  out[15] = static_cast<char>(note);  // bytes 12..15: int32 NOTE, big-endian
  out[19] = static_cast<char>(velocity);
  return 20;
}

int Process(jack_nframes_t n, void* arg) {
  State& s = *static_cast<State*>(arg);
  const jack_nframes_t cycle = jack_last_frame_time(s.client);
  if (!s.armed.load(std::memory_order_acquire)) {
    jack_midi_clear_buffer(jack_port_get_buffer(s.out, n));
    return 0;
  }
  if (!s.started.load(std::memory_order_relaxed)) {
    // Events are scheduled from the first cycle on: make their frames absolute.
    s.start = cycle + n;
    for (auto& e : s.events) e.frame += s.start;
    for (auto& f : s.onsets) f += s.start;
    s.started.store(true, std::memory_order_release);
  }
  void* buf = jack_port_get_buffer(s.out, n);
  jack_midi_clear_buffer(buf);
  while (s.next < s.events.size() && s.events[s.next].frame < cycle + n) {
    const Event& e = s.events[s.next++];
    if (s.oscFd >= 0) {
      char d[20];
      const std::size_t len = OscNote(e.bytes[1], (e.bytes[0] & 0xF0) == 0x90 ? e.bytes[2] : 0, d);
      if (sendto(s.oscFd, d, len, 0, reinterpret_cast<const sockaddr*>(&s.oscTo), sizeof s.oscTo) ==
          static_cast<ssize_t>(len))
        s.sent.fetch_add(1, std::memory_order_relaxed);
      else
        s.failures.fetch_add(1, std::memory_order_relaxed);
      if ((e.bytes[0] & 0xF0) == 0x90 && s.oscOnset < s.onsets.size())
        s.onsets[s.oscOnset++] = jack_frame_time(s.client);
      continue;
    }
    const jack_nframes_t offset = e.frame >= cycle ? e.frame - cycle : 0;
    if (jack_midi_event_write(buf, offset, e.bytes, 3) == 0)
      s.sent.fetch_add(1, std::memory_order_relaxed);
    else
      s.failures.fetch_add(1, std::memory_order_relaxed);
  }
  if (s.loop) s.looped.fetch_add(jack_midi_get_event_count(jack_port_get_buffer(s.loop, n)));
  if (s.in) {
    const float* x = static_cast<const float*>(jack_port_get_buffer(s.in, n));
    for (jack_nframes_t i = 0; i < n; ++i) {
      const jack_nframes_t frame = cycle + i;
      const bool loud = std::fabs(x[i]) > s.threshold;
      if (s.nextOnset < s.onsets.size() && frame >= s.onsets[s.nextOnset] && loud) {
        // Valid only if the output was quiet for 10 ms before the note-on.
        const bool quietBefore = s.quietSince + 480 <= s.onsets[s.nextOnset];
        s.latency[s.nextOnset] =
            quietBefore ? static_cast<long>(frame - s.onsets[s.nextOnset]) : -1;
        ++s.nextOnset;
      }
      while (s.nextOnset + 1 < s.onsets.size() && frame >= s.onsets[s.nextOnset + 1]) {
        s.latency[s.nextOnset++] = -1;  // never sounded before the next note
      }
      if (loud) s.quietSince = frame + 1;
    }
  }
  return 0;
}

int OnXrun(void* arg) {
  State& s = *static_cast<State*>(arg);
  if (s.started.load(std::memory_order_relaxed)) s.xruns.fetch_add(1, std::memory_order_relaxed);
  return 0;
}

void Add(State& s, double seconds, double rate, unsigned char a, unsigned char b, unsigned char c) {
  s.events.push_back({static_cast<jack_nframes_t>(std::llround(seconds * rate)), {a, b, c}});
}

int Fail(const std::string& what) {
  std::fprintf(stderr, "jack_test_client: %s\n", what.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string to, notes, capture;
  double flood = 0, seconds = 10, period = 0.5;
  int latencyCount = 0, note = 69, oscPort = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--to")
      to = v;
    else if (k == "--notes")
      notes = v;
    else if (k == "--flood")
      flood = std::atof(v.c_str());
    else if (k == "--seconds")
      seconds = std::atof(v.c_str());
    else if (k == "--latency")
      latencyCount = std::atoi(v.c_str());
    else if (k == "--capture")
      capture = v;
    else if (k == "--period")
      period = std::atof(v.c_str());
    else if (k == "--note")
      note = std::atoi(v.c_str());
    else if (k == "--osc-to")
      oscPort = std::atoi(v.c_str());
    else
      return Fail("unknown option " + k);
  }
  if (to.empty()) return Fail("--to PORT is required");

  State s;
  if (oscPort > 0) {
    s.oscFd = socket(AF_INET, SOCK_DGRAM, 0);
    s.oscTo.sin_family = AF_INET;
    s.oscTo.sin_port = htons(static_cast<std::uint16_t>(oscPort));
    inet_pton(AF_INET, "127.0.0.1", &s.oscTo.sin_addr);
    if (s.oscFd < 0) return Fail("--osc-to: no socket");
  }
  jack_status_t status;
  s.client = jack_client_open("msd_test_client", JackNoStartServer, &status);
  if (!s.client) return Fail("cannot connect to the JACK server");
  const double rate = jack_get_sample_rate(s.client);
  s.out = jack_port_register(s.client, "midi_out", JACK_DEFAULT_MIDI_TYPE, JackPortIsOutput, 0);
  if (to == "loopback")
    s.loop = jack_port_register(s.client, "midi_in", JACK_DEFAULT_MIDI_TYPE, JackPortIsInput, 0);
  if (!capture.empty())
    s.in = jack_port_register(s.client, "capture", JACK_DEFAULT_AUDIO_TYPE, JackPortIsInput, 0);

  double lastSecond = 0;
  if (!notes.empty()) {
    // "T:NOTE:VEL:DUR,..."
    std::size_t pos = 0;
    while (pos < notes.size()) {
      const std::size_t end = std::min(notes.find(',', pos), notes.size());
      double t = 0, dur = 0;
      int n = 0, vel = 0;
      if (std::sscanf(notes.substr(pos, end - pos).c_str(), "%lf:%d:%d:%lf", &t, &n, &vel, &dur) !=
          4)
        return Fail("bad --notes item '" + notes.substr(pos, end - pos) + "'");
      Add(s, t, rate, 0x90, static_cast<unsigned char>(n), static_cast<unsigned char>(vel));
      Add(s, t + dur, rate, 0x80, static_cast<unsigned char>(n), 0);
      lastSecond = std::max(lastSecond, t + dur);
      pos = end + 1;
    }
  } else if (flood > 0) {
    // Evenly spaced note-ons and note-offs over two octaves, plus a CC every tenth event.
    const long count = std::lround(flood * seconds);
    for (long i = 0; i < count; ++i) {
      const double t = i / flood;
      const unsigned char key = static_cast<unsigned char>(48 + (i / 2) % 24);
      if (i % 10 == 9)
        Add(s, t, rate, 0xB0, 1, static_cast<unsigned char>(i % 128));
      else if (i % 2 == 0)
        Add(s, t, rate, 0x90, key, 90);
      else
        Add(s, t, rate, 0x80, key, 0);
    }
    lastSecond = seconds;
  } else if (latencyCount > 0) {
    if (!s.in) return Fail("--latency needs --capture PORT");
    for (int k = 0; k < latencyCount; ++k) {
      // A fractional start within the period, so that notes land at varied cycle offsets.
      const double t = 0.3 + k * period + (k * 0.37 - std::floor(k * 0.37)) * 0.01;
      Add(s, t, rate, 0x90, static_cast<unsigned char>(note), 100);
      Add(s, t + period * 0.25, rate, 0x80, static_cast<unsigned char>(note), 0);
      s.onsets.push_back(s.events[s.events.size() - 2].frame);
      lastSecond = t + period;
    }
    s.latency.assign(latencyCount, -2);
  } else {
    return Fail("one of --notes, --flood or --latency is required");
  }
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const Event& a, const Event& b) { return a.frame < b.frame; });

  jack_set_process_callback(s.client, &Process, &s);
  jack_set_xrun_callback(s.client, &OnXrun, &s);
  if (jack_activate(s.client) != 0) return Fail("cannot activate");
  const std::string self = std::string(jack_get_client_name(s.client));
  if (s.loop) to = self + ":midi_in";
  if (jack_connect(s.client, (self + ":midi_out").c_str(), to.c_str()) != 0)
    return Fail("cannot connect to " + to);
  if (s.in && jack_connect(s.client, capture.c_str(), (self + ":capture").c_str()) != 0)
    return Fail("cannot connect from " + capture);
  // Connections are made after activation: start the schedule now that they exist.
  s.armed.store(true, std::memory_order_release);
  while (!s.started.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::duration<double>(lastSecond + 0.3));
  jack_deactivate(s.client);

  std::printf("sent %zu\nwrite_failures %zu\nxruns %d\n", s.sent.load(), s.failures.load(),
              s.xruns.load());
  if (s.loop) std::printf("looped %zu\n", s.looped.load());
  if (latencyCount > 0) {
    std::vector<long> valid;
    for (long l : s.latency) {
      std::printf("latency_frames %ld\n", l);
      if (l >= 0) valid.push_back(l);
    }
    if (valid.empty()) return Fail("no onset detected");
    std::sort(valid.begin(), valid.end());
    const double median = valid.size() % 2
                              ? valid[valid.size() / 2]
                              : 0.5 * (valid[valid.size() / 2 - 1] + valid[valid.size() / 2]);
    jack_latency_range_t range{0, 0};
    if (jack_port_t* p = jack_port_by_name(s.client, "system:playback_1"))
      jack_port_get_latency_range(p, JackPlaybackLatency, &range);
    std::printf("latency_valid %zu\nlatency_min_frames %ld\nlatency_max_frames %ld\n", valid.size(),
                valid.front(), valid.back());
    std::printf("latency_median_frames %.1f\nlatency_median_ms %.3f\n", median,
                1000 * median / rate);
    std::printf("buffer_frames %u\nplayback_latency_frames %u\n", jack_get_buffer_size(s.client),
                range.max);
  }
  jack_client_close(s.client);
  return 0;
}
