// The audio callback never allocates or locks: the real AudioEngine::Process with a real
// ScenePlayer, driven for a whole run with MIDI arriving from another thread, terminal
// commands, preset switches and recording, under the interposer of rt_interpose.cpp.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "host/audio_engine.h"
#include "host/osc_request.h"
#include "host/osc_stream.h"
#include "host/recorder.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/polyphony.h"
#include "instruments/play/scene_player.h"
#include "tests/host/rt_engine.h"

namespace msd::host {
namespace {

std::string ScenePath(const std::string& name) {
  if (name == "sine") return std::string(MSD_HOST_TEST_DATA) + "/sine.toml";
  return name;
}

class RtSafety : public ::testing::TestWithParam<std::string> {};

TEST_P(RtSafety, CallbackNeitherAllocatesNorLocks) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 3000;  // 4 s of audio
  EngineConfig config = RtConfig(kRate);
  auto make = [&] {
    return std::make_unique<ScenePlayer>(LoadScene(ScenePath(GetParam())), kRate, 256);
  };
  ProbedEngine engine(config, make());
  const std::string wav =
      (std::filesystem::temp_directory_path() / ("rt_safety_" + GetParam() + ".wav")).string();
  Recorder recorder(wav, static_cast<int>(kRate), 2);
  engine.AttachRecorder(&recorder);
  SpscQueue<HostMidiEvent>& keys = engine.AddMidiSource();
  SpscQueue<HostMidiEvent>& knobs = engine.AddMidiSource();

  std::atomic<int> block{0};
  std::atomic<bool> done{false};
  std::atomic<int> sent{0};
  // The MIDI input thread: notes and CCs, several per block.
  std::thread midi([&] {
    int n = 0;
    while (!done.load()) {
      const std::uint8_t note = static_cast<std::uint8_t>(48 + n % 24);
      HostMidiEvent e{SteadyNowNs(), static_cast<std::uint8_t>(n % 2 ? 0x80 : 0x90), note, 100};
      if (keys.TryPush(e)) sent.fetch_add(1);
      HostMidiEvent cc{SteadyNowNs(), 0xB0, 1, static_cast<std::uint8_t>(n % 128)};
      if (knobs.TryPush(cc)) sent.fetch_add(1);
      ++n;
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
  });
  // The control thread: commands (CCs, tick-rate and integrator switches) and two preset
  // switches, built off the audio thread.
  std::thread control([&] {
    int switches = 0, commands = 0;
    while (!done.load()) {
      engine.CollectRetired();
      const int b = block.load();
      if (switches < 2 && b > (switches + 1) * kBlocks / 3) {
        auto next = make();
        while (!engine.PostPlayer(next)) engine.CollectRetired();
        ++switches;
      }
      SceneCommand c = SceneCommand::ControlChange{1, static_cast<float>(b % 128)};
      if (++commands % 16 == 5) {
        c = SceneCommand::SetTickRate{commands % 32 < 16 ? 400.0 : 150.0};
      } else if (commands % 16 == 13) {
        c = SceneCommand::SetIntegrator{static_cast<IntegratorKind>((commands / 16) % 5),
                                        1 + (commands / 16) % 2};  // every integrator in turn
      } else if (commands % 16 == 9) {
        c = SceneCommand::Bang{};
      }
      engine.PostCommand(c);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });

  std::vector<float> out(kFrames * 2);
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    block.store(i);
    std::this_thread::sleep_for(std::chrono::microseconds(100));  // let the other threads run
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  midi.join();
  control.join();
  // Whatever is still queued reaches the scene in the next blocks.
  for (int i = 0; i < 50; ++i) engine.Process(out.data(), kFrames, SteadyNowNs(), false);
  recorder.Stop();
  const EngineStatus s = engine.ReadStatus();

  EXPECT_EQ(rt.callbacks, static_cast<std::uint64_t>(kBlocks));
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(s.presetSwitches, 2u);
  EXPECT_EQ(s.midiReceived, static_cast<std::uint64_t>(sent.load()));
  EXPECT_EQ(engine.MidiDropped(), 0u);
  EXPECT_GT(s.midiReceived, 1000u);
  EXPECT_EQ(s.recorderOverruns, 0u);
  EXPECT_EQ(recorder.FramesWritten(), static_cast<std::uint64_t>(kBlocks + 50) * kFrames);
  std::filesystem::remove(wav);
}

// The probe itself must see what it is meant to catch: a test that cannot fail proves nothing.
TEST(RtProbe, CountsAllocationAndLockInsideTheCallbackOnly) {
  const RtProbeCounts a = msd_rt_probe_counts();
  auto* outside = new int(1);
  delete outside;
  const RtProbeCounts b = msd_rt_probe_counts();
  EXPECT_EQ(b.allocations, a.allocations);
  msd_rt_probe.enter();
  // Through volatile pointers, so that the compiler cannot elide the pair.
  void* (*volatile allocate)(std::size_t) = &std::malloc;
  void (*volatile release)(void*) = &std::free;
  release(allocate(100));
  auto* volatile inside = new std::vector<int>(100);
  delete inside;
  pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
  pthread_mutex_lock(&m);
  pthread_mutex_unlock(&m);
  msd_rt_probe.leave();
  const RtProbeCounts c = msd_rt_probe_counts();
  EXPECT_GE(c.allocations - b.allocations, 2u);
  EXPECT_GE(c.frees - b.frees, 2u);
  EXPECT_EQ(c.mutexLocks - b.mutexLocks, 1u);
  EXPECT_EQ(c.callbacks - b.callbacks, 1u);
}

TEST(RtProbe, CountsWaitsInsideTheCallbackOnly) {
  const std::uint64_t a = msd_rt_probe_waits();
  std::this_thread::sleep_for(std::chrono::microseconds(10));
  EXPECT_EQ(msd_rt_probe_waits(), a);
  msd_rt_probe.enter();
  std::this_thread::sleep_for(std::chrono::microseconds(10));
  msd_rt_probe.leave();
  EXPECT_EQ(msd_rt_probe_waits() - a, 1u);
}

// Audio-rate scenes (tick_rate = "audio") under a note flood: every block brings several
// notes, each a pluck (string) or a hammer strike (membrane), from a MIDI thread that pushes
// as fast as the queue takes them. 0 allocations, frees, locks and waits in the callback.
class RtSafetyExciters : public ::testing::TestWithParam<std::string> {};

TEST_P(RtSafetyExciters, NoteFloodNeitherAllocatesLocksNorWaits) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 1500;  // 2 s of audio
  EngineConfig config = RtConfig(kRate);
  ProbedEngine engine(config, std::make_unique<ScenePlayer>(LoadScene(GetParam()), kRate, 256));
  SpscQueue<HostMidiEvent>& keys = engine.AddMidiSource();
  std::atomic<bool> done{false};
  std::atomic<int> sent{0};
  std::thread midi([&] {
    for (int n = 0; !done.load(); ++n) {
      const std::uint8_t note = static_cast<std::uint8_t>(36 + n % 48);
      const std::uint8_t vel = static_cast<std::uint8_t>(1 + n % 127);
      if (keys.TryPush({SteadyNowNs(), static_cast<std::uint8_t>(n % 3 ? 0x90 : 0x80), note, vel}))
        sent.fetch_add(1);
      if (n % 8 == 7) std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  });
  std::vector<float> out(kFrames * 2);
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  midi.join();
  const EngineStatus s = engine.ReadStatus();
  EXPECT_EQ(rt.callbacks, static_cast<std::uint64_t>(kBlocks));
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(rt.waits, 0u);
  EXPECT_GT(s.midiReceived, 5u * kBlocks);  // a flood: several notes every block
  bool finite = true;
  for (float v : out) finite &= std::isfinite(v);
  EXPECT_TRUE(finite);
}

// [scene] polyphony under a flood of 1,000 notes a second (about 1.3 a block of 64 frames at
// 48 kHz), from 24 to 108 so that some are clamped, note-offs, the sustain pedal and CCs
// between them: allocation, steals (more notes than copies), retuning, release, the pedal and
// CC bindings on every link's K and D (applied to every copy). The copies are ticked wide. 0
// allocations, frees, locks and waits in the callback.
class RtSafetyPolyphony : public ::testing::TestWithParam<std::string> {};

// The preset with CC 1 on every link's K (0.8 to 1.2 of the first's) and CC 2 on their D.
std::shared_ptr<const msd::Scene> WithCcBindings(const std::string& preset) {
  SceneDef def = LoadScene(preset)->Def();
  for (int cc : {1, 2}) {
    CcBinding b;
    b.cc = cc;
    b.param = cc == 1 ? CcParam::kStiffness : CcParam::kDamping;
    for (std::size_t l = 0; l < def.links.size(); ++l) b.links.push_back(static_cast<int>(l));
    const double v = cc == 1 ? def.links.at(0).stiffness : def.links.at(0).damping;
    b.outMin = cc == 1 ? 0.8 * v : 0.0;
    b.outMax = cc == 1 ? 1.2 * v : 2.0 * v;
    def.ccs.push_back(b);
  }
  return std::make_shared<msd::Scene>(std::move(def));
}

TEST_P(RtSafetyPolyphony, ThousandNotesASecondNeitherAllocateLockNorWait) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 1500;  // 2 s of audio
  EngineConfig config = RtConfig(kRate);
  auto owned = std::make_unique<ScenePlayer>(WithCcBindings(GetParam()), kRate, 256);
  const ScenePlayer* player = owned.get();
  ASSERT_TRUE(player->Polyphonic()->Wide()) << player->Polyphonic()->LayoutNote();
  ProbedEngine engine(config, std::move(owned));
  SpscQueue<HostMidiEvent>& keys = engine.AddMidiSource();
  std::atomic<bool> done{false};
  std::atomic<int> sent{0}, notes{0};
  std::thread midi([&] {
    const auto start = std::chrono::steady_clock::now();
    for (int n = 0; !done.load();) {
      // 1,000 note-ons a second: the n-th is due at n ms.
      if (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(n)) {
        std::this_thread::sleep_for(std::chrono::microseconds(100));
        continue;
      }
      const std::uint8_t note = static_cast<std::uint8_t>(24 + (n * 7) % 85);
      const HostMidiEvent on{SteadyNowNs(), 0x90, note, static_cast<std::uint8_t>(1 + n % 127)};
      const HostMidiEvent off{SteadyNowNs(), 0x80,
                              static_cast<std::uint8_t>(24 + (n * 7 + 85 - 21) % 85), 0};
      const HostMidiEvent pedal{SteadyNowNs(), 0xB0, 64,
                                static_cast<std::uint8_t>((n / 16) % 2 ? 127 : 0)};
      if (keys.TryPush(on)) notes.fetch_add(1);
      keys.TryPush(off);
      if (n % 16 == 0) keys.TryPush(pedal);
      if (n % 4 == 0)
        keys.TryPush(HostMidiEvent{SteadyNowNs(), 0xB0, static_cast<std::uint8_t>(1 + n / 4 % 2),
                                   static_cast<std::uint8_t>(n % 128)});
      sent.fetch_add(1);
      ++n;
    }
  });
  std::vector<float> out(kFrames * 2);
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    std::this_thread::sleep_for(std::chrono::microseconds(1333));  // about real time
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  midi.join();
  EXPECT_EQ(rt.callbacks, static_cast<std::uint64_t>(kBlocks));
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(rt.waits, 0u);
  const SceneCounters c = player->Counters();
  EXPECT_GT(notes.load(), 1500);    // about 1,000 a second for 2 s or more
  EXPECT_GT(c.notesStolen, 1000u);  // steals
  EXPECT_GT(c.notesClamped, 0u);    // above the playable range
  bool finite = true;
  for (float v : out) finite &= std::isfinite(v);
  EXPECT_TRUE(finite);
}

INSTANTIATE_TEST_SUITE_P(Polyphony, RtSafetyPolyphony, ::testing::Values("keys", "bell"),
                         [](const auto& info) { return info.param; });

INSTANTIATE_TEST_SUITE_P(AudioRate, RtSafetyExciters,
                         ::testing::Values("string", "membrane", "delaunay"),
                         [](const auto& info) { return info.param; });

// Structural edits while playing (issue 6): each one is resolved and its tick plan compiled
// on the control thread; the callback only applies a few index operations and swaps the plan
// in. Under the interposer, with the callback running: 0 allocations, 0 frees, 0 locks.
TEST(RtSafetyEdits, StructuralEditsInstallWithoutAllocating) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 64;
  constexpr int kBlocks = 2600;  // room for the 23 edits, one every 100 blocks
  EngineConfig config = RtConfig(kRate);
  auto player = std::make_unique<ScenePlayer>(LoadScene("additive"), kRate, 256);
  ScenePlayer* live = player.get();
  ProbedEngine engine(config, std::move(player));
  const std::vector<std::string> edits = {"setLMax chain 2",
                                          "setPow 5 2",
                                          "setFixed 7",
                                          "setD2 3 0.01",
                                          "setLMin chain 0.1",
                                          "setLMax chain inf",
                                          "setPow 5 1",
                                          "setMobile 7",
                                          "setD2 3 0",
                                          "setLMin chain 0",
                                          "deleteLink 20",
                                          "deleteMass 29",
                                          "setFixed m",
                                          "setMobile m",
                                          "setLinkKind 5 tangential 1 0",
                                          "setLinkKind 5 normal 0 1",
                                          "setLinkKind chain tangential 1 1",
                                          "setLinkKind chain plain",
                                          "mass a_new_mass_with_a_long_name mobile 1 0.5 0.5",
                                          "link new_link a_new_mass_with_a_long_name 0 0.1 0",
                                          "forceX a_new_mass_with_a_long_name 0.01",
                                          "restore",
                                          "reset"};
  std::atomic<int> block{0};
  std::atomic<bool> done{false};
  int posted = 0;
  std::thread control([&] {
    while (!done.load()) {
      live->CollectEdits();
      if (posted < static_cast<int>(edits.size()) && block.load() > 100 * (posted + 1)) {
        CommandGate gate(
            *live, [&](const SceneCommand& c, std::int64_t) { return engine.PostCommand(c); });
        ASSERT_EQ(gate.Edit(edits[posted]), "");
        ++posted;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  std::vector<float> out(kFrames * 2);
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    block.store(i);
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  control.join();
  live->CollectEdits();
  EXPECT_EQ(posted, static_cast<int>(edits.size()));
  EXPECT_EQ(live->EditsInstalled(), edits.size());  // every plan fitted the live structure
  EXPECT_EQ(live->EditsRebuiltInPlace(), 0u);
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(engine.ReadStatus().samplesSanitised, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, RtSafety,
                         ::testing::Values("sine", "additive", "granular", "scale13", "string",
                                           "membrane", "flock"),
                         [](const auto& info) { return info.param; });

// Many outputs (issue 31): a 16-channel scene on a 16-output engine, with a switch to the
// mono `sine` and back (the scratch buffers are sized for kMaxChannels at load), notes
// arriving, and a 16-channel recording: no allocation, free or lock, and every one of the 16
// outputs sounds before the switch.
TEST(RtSafetyChannels, SixteenOutputsNeitherAllocateNorLock) {
  constexpr double kRate = 48000;
  constexpr int kFrames = 128, kBlocks = 600, kChannels = 16;
  const std::string sixteen = std::string(MSD_HOST_TEST_DATA) + "/../../cli/data/sixteen.toml";
  EngineConfig config = RtConfig(kRate);
  config.outputChannels = kChannels;
  auto make = [&](const std::string& scene) {
    return std::make_unique<ScenePlayer>(LoadScene(scene), kRate, 256);
  };
  ProbedEngine engine(config, make(sixteen));
  const std::string wav =
      (std::filesystem::temp_directory_path() / "rt_safety_sixteen.wav").string();
  Recorder recorder(wav, static_cast<int>(kRate), kChannels);
  engine.AttachRecorder(&recorder);
  SpscQueue<HostMidiEvent>& keys = engine.AddMidiSource();
  std::vector<float> out(static_cast<std::size_t>(kFrames) * kChannels);
  std::vector<double> peak(kChannels, 0.0);
  std::vector<std::unique_ptr<ScenePlayer>> next;  // built before the probed run
  next.push_back(make(ScenePath("sine")));
  next.push_back(make(sixteen));
  const RtWindow window;
  for (int i = 0; i < kBlocks; ++i) {
    if (i == kBlocks / 3 || i == 2 * kBlocks / 3) {
      std::unique_ptr<ScenePlayer> p = std::move(next[i == kBlocks / 3 ? 0 : 1]);
      while (!engine.PostPlayer(p)) engine.CollectRetired();
    }
    keys.TryPush({SteadyNowNs(), static_cast<std::uint8_t>(i % 2 ? 0x80 : 0x90), 69, 100});
    engine.Process(out.data(), kFrames, SteadyNowNs(), false);
    engine.CollectRetired();
    if (i < kBlocks / 3)  // the sixteen scene, before the first switch
      for (int f = 0; f < kFrames; ++f)
        for (int c = 0; c < kChannels; ++c)
          peak[c] = std::max(peak[c], std::fabs(static_cast<double>(out[f * kChannels + c])));
  }
  const RtCounts rt = window.Counts();
  recorder.Stop();
  EXPECT_EQ(rt.callbacks, static_cast<std::uint64_t>(kBlocks));
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  EXPECT_EQ(engine.ReadStatus().presetSwitches, 2u);
  EXPECT_EQ(recorder.FramesWritten(), static_cast<std::uint64_t>(kBlocks) * kFrames);
  for (int c = 0; c < kChannels; ++c) EXPECT_GT(peak[c], 0.2) << "output " << c + 1;
  std::filesystem::remove(wav);
}

// A scene's msd script with scheduled `at` messages (a Pd patch ported over), played by the
// callback: every kind of message that creates nothing runs with 0 allocations, names
// resolved at the tick into reserved room. A scheduled creation does allocate, and the same
// probe sees it (so the first check can fail). Before the fix, each of these scenes also
// allocated 3 times in its first tick (the tick plan, built on the audio thread), and
// grabMass once more (its error text, built before the check).
std::string ScheduledScript(bool withCreation) {
  std::string text =
      "dims 2\n"
      "mass end fixed 1 0 0\n"
      "mass m mobile 1 1 0.2\nmass m mobile 1 2 -0.1\nmass m mobile 1 3 0.3\n"
      "mass end fixed 1 4 0\n"
      "link chain 0 1 0.05 0.01\nlink chain 1 2 0.05 0.01\nlink chain 2 3 0.05 0.01\n"
      "link chain 3 4 0.05 0.01\n"
      "at 10 forceX m 0.5\nat 12 forceN 2 m -0.2\nat 14 posY 2 0.4\nat 16 speedX 3 0.01\n"
      "at 18 setK chain 0.06\nat 20 setD chain 0.02\nat 22 setL chain 0.9\nat 24 setM m 2\n"
      "at 26 setLMax chain 3\nat 28 setPow 2 2\nat 30 setD2 1 0.001\nat 32 setLMin chain 0\n"
      "at 34 Xmin -5\nat 36 Nmax 2 5\nat 38 grabMass 2 0.2 1\nat 40 grabMass 2.1 0.3 1\n"
      "at 42 grabMass 2.1 0.3 0\nat 44 setFixed 3\nat 46 setMobile 3\nat 48 deleteLink 3\n"
      "at 50 deleteMass 3\n";
  // (and a series link, whose damper state takes a side row reserved at load; a table link,
  // whose table the dry run read at load, deleted again: the model keeps the table, nothing is
  // freed; and mass 3 with link 2, deleted above, made again in their places by `undelete`)
  if (withCreation)
    text +=
        "at 60 mass late mobile 1 9 9\nat 62 sLink slow 0 1 0.05 2\n"
        "at 64 tabLink tab 0 1 0 0.01 msd_rt_table.txt\nat 66 deleteLink tab\n"
        "at 70 undelete 3 mass m mobile 1 3 0.3\nat 72 undelete 2 link chain 2 3 0.05 0.01\n";
  return text;
}

// The script's scene played for 400 blocks of 64 frames; `counts`: the probe's over them.
struct ScheduledRun {
  ScenePlayer* player = nullptr;  // owned by engine
  std::unique_ptr<ProbedEngine> engine;
  RtCounts counts{};
};

ScheduledRun RunScheduled(const std::string& name, bool withCreation) {
  const auto path = std::filesystem::temp_directory_path() / name;
  {
    std::ofstream out(path);
    out << ScheduledScript(withCreation);
    std::ofstream(path.parent_path() / "msd_rt_table.txt") << "-1 -0.1\n0 0\n1 0.1\n";
  }
  EngineConfig config = RtConfig(48000);
  auto owned = std::make_unique<ScenePlayer>(LoadScene(path.string()), 48000.0, 256);
  ScheduledRun run;
  run.player = owned.get();
  run.engine = std::make_unique<ProbedEngine>(config, std::move(owned));
  std::vector<float> out(64 * 2);
  const RtWindow window;
  for (int i = 0; i < 400; ++i) run.engine->Process(out.data(), 64, SteadyNowNs(), false);
  run.counts = window.Counts();
  return run;
}

TEST(RtSafetyScript, ScheduledMessagesRunWithoutAllocating) {
  const ScheduledRun run = RunScheduled("msd_rt_scheduled.msd", false);
  const ScenePlayer& player = *run.player;
  EXPECT_EQ(run.counts.callbacks, 400u);
  EXPECT_GT(player.Counters().ticks, 60u);     // every scheduled tick has passed
  EXPECT_EQ(player.MassValue(3, 0, 0), 0.0);   // deleteMass 3 ran: it reads 0 now
  EXPECT_NE(player.MassValue(2, 1, 0), -0.1);  // the rest moved
  EXPECT_EQ(run.counts.allocations, 0u);
  EXPECT_EQ(run.counts.frees, 0u);
  EXPECT_EQ(run.counts.mutexLocks, 0u);
}

TEST(RtSafetyScript, AScheduledCreationRunsInTheRoomReservedAtLoad) {
  // The load-time dry run counts the schedule's creations and reserves room for them, and
  // their names are interned at load: `at 60 mass late ...` runs with 0 allocations.
  const ScheduledRun run = RunScheduled("msd_rt_scheduled_creation.msd", true);
  EXPECT_GT(run.player->Counters().ticks, 60u);
  EXPECT_EQ(run.player->MassValue(5, 0, 0), 9.0);         // it exists (creation number 5)
  EXPECT_EQ(run.player->Counters().messagesNoRoom, 0u);   // the sLink found its room
  EXPECT_EQ(run.player->Counters().messagesMissing, 0u);  // and so did the rest
  EXPECT_NE(run.player->MassValue(3, 0, 0), 0.0);         // mass 3 made again by undelete
  EXPECT_EQ(run.counts.allocations, 0u);
  EXPECT_EQ(run.counts.frees, 0u);
}

TEST(RtSafetyScript, TheProbeSeesAnAllocationOnTheAudioThread) {
  // The checks above can fail: a tick observer that allocates is counted.
  EngineConfig config = RtConfig(48000);
  auto owned = std::make_unique<ScenePlayer>(LoadScene("sine"), 48000.0, 256);
  std::vector<std::unique_ptr<int>> kept;
  kept.reserve(1000);
  owned->SetTickObserver([&kept](const ScenePlayer&) { kept.push_back(std::make_unique<int>(1)); });
  ProbedEngine engine(config, std::move(owned));
  std::vector<float> out(64 * 2);
  const RtWindow window;
  for (int i = 0; i < 100; ++i) engine.Process(out.data(), 64, SteadyNowNs(), false);
  const RtCounts rt = window.Counts();
  EXPECT_GE(rt.allocations, kept.size());
  EXPECT_GT(kept.size(), 0u);
}

// The first crash of the typed-vocabulary issue, on the callback path: an edit deletes a mass
// that scheduled messages still name. They become counted no-ops: no exception (the test
// would abort), no allocation, and the skipped counter goes up.
TEST(RtSafetyScript, ScheduledMessagesNamingWhatAnEditRemovedAreCountedNoOps) {
  const auto path = std::filesystem::temp_directory_path() / "msd_rt_edit_vs_schedule.msd";
  {
    std::ofstream out(path);
    out << "dims 1\nmass a fixed 1 0\nmass m mobile 1 1\nlink s a m 0.1 0.01\n"
           "at 100 forceX m 1\nat 120 setK s 0.2\nat 140 forceX 1 0.5\nat 160 deleteLink s\n";
  }
  EngineConfig config = RtConfig(48000);
  auto owned = std::make_unique<ScenePlayer>(LoadScene(path.string()), 48000.0, 256);
  ScenePlayer* live = owned.get();
  ProbedEngine engine(config, std::move(owned));
  std::vector<float> out(64 * 2);
  for (int i = 0; i < 20; ++i) engine.Process(out.data(), 64, SteadyNowNs(), false);
  CommandGate gate(*live,
                   [&](const SceneCommand& c, std::int64_t) { return engine.PostCommand(c); });
  ASSERT_EQ(gate.Edit("deleteMass m"), "");
  const RtWindow window;
  for (int i = 0; i < 800; ++i) engine.Process(out.data(), 64, SteadyNowNs(), false);
  const RtCounts rt = window.Counts();
  live->CollectEdits();
  const SceneCounters c = live->Counters();
  EXPECT_GT(c.ticks, 160u);
  EXPECT_EQ(c.messagesMissing, 4u);  // forceX m, setK s, forceX 1, deleteLink s: all gone
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(live->EditsInstalled(), 1u);
}

// OSC traffic against the callback: requests parsed off the audio thread (the one parser in
// front of the msd language), posted as edits and commands; the stream's ring filled by the
// audio thread every 2 ticks and after each query, drained by a sender thread. The audio
// thread allocates, frees and locks nothing.
TEST(RtSafetyOsc, RequestsAndTheStreamRunWithoutAllocating) {
  EngineConfig config = RtConfig(48000);
  auto owned = std::make_unique<ScenePlayer>(LoadScene("additive"), 48000.0, 256);
  ScenePlayer* live = owned.get();
  OscStream stream(64, 64, 256, {OscSelection{}}, 2);
  stream.SetActive(live);
  live->SetTickObserver([&stream](const ScenePlayer& p) { stream.OnTick(p); });
  ProbedEngine engine(config, std::move(owned));
  engine.SetBlockHook(&stream);
  std::atomic<bool> done{false};
  std::atomic<int> posted{0}, sent{0};
  std::thread control([&] {
    const OscArg force[] = {{'f', 25, {}}, {'f', 0.001, {}}};  // Pd's ,ff: an id as a float
    const OscArg cc[] = {{'i', 1, {}}, {'i', 64, {}}};
    const OscArg get[] = {{'s', 0, "massesPos"}};
    for (int i = 0; !done.load(); ++i) {
      live->CollectEdits();
      const OscRequest r = i % 3 == 0   ? ParseOscRequest("/msd/forceX", force, 2)
                           : i % 3 == 1 ? ParseOscRequest("/cc", cc, 2)
                                        : ParseOscRequest("/msd/get", get, 2);
      if (r.kind == OscRequest::Kind::kMsd) {
        try {
          SceneEdit* e = live->PrepareMessage(r.msd);
          if (engine.PostCommand(SceneCommand::Edit{e}))
            ++posted;
          else
            live->CancelEdit(e);
        } catch (const ScriptError&) {  // edits in flight: the next round
        }
      } else if (r.kind == OscRequest::Kind::kScene) {
        posted += engine.PostCommand(r.scene);
      } else {
        // msd's forms answered on the audio thread: massesPos of every mass, massesPosMean,
        // massesSpeedsNo 3, the flat list massesPosL and infosL's echoes.
        OscQuery q;
        q.count = 5;
        q.what[1].form = MsdGetForm::kMean;
        q.what[2].selector = MsdSelector::kMassesSpeeds;
        q.what[2].form = MsdGetForm::kNo;
        q.what[2].target = {MsdTarget::Kind::kId, 3, -1, 0};
        q.what[3].verb = MsdVerb::kList;
        q.what[3].form = MsdGetForm::kList;
        q.what[4].verb = MsdVerb::kInfos;
        q.what[4].form = MsdGetForm::kInfo;
        posted += stream.PostQuery(q);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  std::thread sender([&] {
    while (!done.load()) {
      if (stream.Front()) {
        stream.Pop();
        ++sent;
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    }
  });
  std::vector<float> out(64 * 2);
  const RtWindow window;
  for (int i = 0; i < 3000; ++i) {
    engine.Process(out.data(), 64, SteadyNowNs(), false);
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const RtCounts rt = window.Counts();
  done.store(true);
  control.join();
  sender.join();
  live->CollectEdits();
  EXPECT_GT(posted.load(), 100);
  EXPECT_GT(sent.load(), 100);  // stream frames and query answers went out
  EXPECT_GT(stream.Counters().framesWritten, 100u);
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
}

}  // namespace
}  // namespace msd::host
