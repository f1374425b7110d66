// msd messages from every way in at once: a script's `at TICK` schedule, live edits and
// commands, in each order. The two crashes of the typed-vocabulary issue are replayed here
// (a scheduled message naming a mass an edit deleted; an edit resolved on a copy of the model
// that had not run a scheduled deletion), and each order must give exactly the motion of the
// same messages all scheduled in that order, with the copy of the model following the live one.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "instruments/play/scene_edit.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

constexpr int kOrderTickFrames = 240;  // a tick every 240 samples: 200 Hz at 48 kHz

// A fixed-ended chain a - b - c - d - f of plain links l1..l4 (repro 2 of the issue).
const char* kOrderChain =
    "dims 1\n"
    "mass a fixed 1 0\nmass b mobile 1 1.2\nmass c mobile 1 2\nmass d mobile 1 2.9\n"
    "mass f fixed 1 4\n"
    "link l1 a b 0.1 0.01\nlink l2 b c 0.1 0.01\nlink l3 c d 0.1 0.01\nlink l4 d f 0.1 0.01\n";

std::shared_ptr<const Scene> Load(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "msd_test_message_order";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return LoadScene(path);
}

std::vector<double> State(const ScenePlayer& p, int masses) {
  std::vector<double> x;
  for (int id = 0; id < masses; ++id)
    for (int what = 0; what < 2; ++what) x.push_back(p.MassValue(id, 0, what));
  return x;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void Blocks(ScenePlayer& p, int n) {
  std::vector<float> out(kOrderTickFrames);
  for (int i = 0; i < n; ++i) p.Process({}, out, kOrderTickFrames);  // one tick a block
}

TEST(MessageOrder, AScheduledMessageWhoseMassAnEditDeletedIsACountedNoOp) {
  // Repro 1: `at 300 forceX m 1` after `edit deleteMass m` used to throw on the audio thread.
  ScenePlayer p(Load("repro1.msd",
                     "dims 1\nmass a fixed 1 0\nmass m mobile 1 1\n"
                     "link s a m 0.1 0.01\nat 300 forceX m 1\n"),
                48000, kOrderTickFrames);
  Blocks(p, 200);
  p.Apply(SceneCommand::Edit{p.PrepareEdit("deleteMass m")});
  Blocks(p, 200);  // past tick 300
  EXPECT_EQ(p.Counters().ticks, 400u);
  EXPECT_EQ(p.Counters().messagesMissing, 1u);
  EXPECT_EQ(p.CollectEdits(), 1);
}

TEST(MessageOrder, EditsAfterAScheduledDeletionResolveOnTheModelAsItIsThen) {
  // Repro 2: `at 100 deleteMass a`, then (after tick 100) `edit deleteLink l4` and `edit
  // deleteMass f`. The copy used to resolve them on a model that still held a, so their
  // indices pointed past the live arrays. Now the copy has run the deletion too: the edits
  // do what the same messages scheduled at that tick do, bit for bit, with plans that fit.
  const std::string script = std::string(kOrderChain) + "at 100 deleteMass a\n";
  ScenePlayer reference(Load("repro2-ref.msd", script + "at 150 deleteLink l4\n"
                                                        "at 150 deleteMass f\n"),
                        48000, kOrderTickFrames);
  ScenePlayer live(Load("repro2.msd", script), 48000, kOrderTickFrames);
  Blocks(reference, 150);
  Blocks(live, 150);
  live.Apply(SceneCommand::Edit{live.PrepareEdit("deleteLink l4")});
  live.Apply(SceneCommand::Edit{live.PrepareEdit("deleteMass f")});
  EXPECT_THROW(live.PrepareEdit("deleteMass a"), ScriptError);  // gone: said at once
  Blocks(reference, 300);
  Blocks(live, 300);
  EXPECT_TRUE(SameBits(State(reference, 5), State(live, 5)));
  live.CollectEdits();
  EXPECT_EQ(live.EditsInstalled(), 2u);
  EXPECT_EQ(live.EditsRebuiltInPlace(), 0u);
  EXPECT_EQ(live.CopyResyncs(), 0u);
}

TEST(MessageOrder, AnEditPreparedBeforeAScheduledDeletionButRunAfterItResyncsTheCopy) {
  // The race between the threads: the copy runs the edit at tick 90, but the live model
  // reaches tick 100 (its scheduled deletion) before the edit arrives. The copy learns the
  // live order from the tick stamped on the edit and rebuilds itself, so the next edit's plan
  // fits again and the motion is that of the messages in the live order.
  const std::string script = std::string(kOrderChain) + "at 100 deleteMass a\n";
  ScenePlayer reference(Load("race-ref.msd", script + "at 110 setLMax l3 0.95\n"
                                                      "at 200 deleteLink l2\n"),
                        48000, kOrderTickFrames);
  ScenePlayer live(Load("race.msd", script), 48000, kOrderTickFrames);
  Blocks(reference, 90);
  Blocks(live, 90);
  SceneEdit* late = live.PrepareEdit("setLMax l3 0.95");  // the copy: before tick 100
  Blocks(reference, 20);
  Blocks(live, 20);
  live.Apply(SceneCommand::Edit{late});  // the live model: at tick 110, after the deletion
  Blocks(reference, 90);
  Blocks(live, 90);
  live.Apply(SceneCommand::Edit{live.PrepareEdit("deleteLink l2")});
  Blocks(reference, 200);
  Blocks(live, 200);
  EXPECT_TRUE(SameBits(State(reference, 5), State(live, 5)));
  live.CollectEdits();
  EXPECT_EQ(live.CopyResyncs(), 1u);
  EXPECT_EQ(live.EditsRebuiltInPlace(), 1u);  // the late one: compiled for the copy's order
  EXPECT_EQ(live.EditsInstalled(), 1u);       // after the resync, plans fit again
}

TEST(MessageOrder, ScheduledEditedAndCommandedInEachOrder) {
  // Each order of a scheduled structural message (at 100 deleteLink l1), an edit (setPow l3
  // 2) and a command (reset, ordered with the edits), against the same messages scheduled.
  struct Case {
    const char* name;
    int editTick, resetTick;  // before the tick: -1 for none
    const char* reference;    // the same, scheduled
  };
  const Case cases[] = {
      {"edit-then-schedule", 50, -1, "at 50 setPow l3 2\n"},
      {"schedule-then-edit", 150, -1, "at 150 setPow l3 2\n"},
      {"edit-schedule-reset", 50, 150, "at 50 setPow l3 2\nat 150 restore\n"},
      {"reset-then-edit", 180, 150, "at 150 restore\nat 180 setPow l3 2\n"},
      {"schedule-reset-edit-same-tick", 150, 150, "at 150 restore\nat 150 setPow l3 2\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string script = std::string(kOrderChain) + "at 100 deleteLink l1\n";
    ScenePlayer reference(Load(std::string(c.name) + "-ref.msd", script + c.reference), 48000,
                          kOrderTickFrames);
    ScenePlayer live(Load(std::string(c.name) + ".msd", script), 48000, kOrderTickFrames);
    Blocks(reference, 300);
    int tick = 0;
    auto until = [&](int t) {
      Blocks(live, t - tick);
      tick = t;
    };
    const bool resetFirst = c.resetTick >= 0 && c.resetTick <= c.editTick;
    if (resetFirst) {
      until(c.resetTick);
      live.Apply(SceneCommand::Edit{live.PrepareEdit("restore")});
    }
    until(c.editTick);
    live.Apply(SceneCommand::Edit{live.PrepareEdit("setPow l3 2")});
    if (c.resetTick >= 0 && !resetFirst) {
      until(c.resetTick);
      live.Apply(SceneCommand::Edit{live.PrepareEdit("restore")});
    }
    until(300);
    EXPECT_TRUE(SameBits(State(reference, 5), State(live, 5)));
    // The copy followed: one more edit still finds l1 only where the live model has it.
    const bool l1Alive = c.resetTick >= 0;  // reset after tick 100 brings it back
    if (l1Alive) {
      live.Apply(SceneCommand::Edit{live.PrepareEdit("setK l1 0.2")});
    } else {
      EXPECT_THROW(live.PrepareEdit("setK l1 0.2"), ScriptError);
    }
    live.CollectEdits();
    EXPECT_EQ(live.EditsRebuiltInPlace(), 0u);
    EXPECT_EQ(live.CopyResyncs(), 0u);
  }
}

TEST(MessageOrder, LiveCreationsUseTheRoomReservedAndAreRefusedPastIt) {
  // [model] reserve_masses: room for live `mass` edits; past it PrepareEdit says so at once.
  const auto dir = std::filesystem::temp_directory_path() / "msd_test_message_order";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "tiny.msd") << "dims 2\nmass a fixed 1 0 0\n";
    std::ofstream(dir / "tiny.toml") << "[model]\ndims = 2\nscript = \"tiny.msd\"\n"
                                        "reserve_masses = 2\nreserve_links = 1\n";
  }
  ScenePlayer p(LoadScene((dir / "tiny.toml").string()), 48000, kOrderTickFrames);
  p.Apply(SceneCommand::Edit{p.PrepareEdit("mass n mobile 1 1 0")});
  p.Apply(SceneCommand::Edit{p.PrepareEdit("link spring a n 0.1 0.01")});
  p.Apply(SceneCommand::Edit{p.PrepareEdit("forceX n 0.5")});
  p.Apply(SceneCommand::Edit{p.PrepareEdit("mass a_brand_new_long_name mobile 1 0 1")});
  try {
    p.PrepareEdit("mass m mobile 1 2 0");  // a third: no room
    FAIL() << "accepted past the reserved room";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("reserve_masses"), std::string::npos) << e.what();
  }
  Blocks(p, 50);
  EXPECT_NE(p.MassValue(1, 0, 0), 1.0);  // pushed, and the spring pulls n back
  EXPECT_EQ(p.MassValue(2, 1, 0), 1.0);  // the third mass, at rest
  p.CollectEdits();
  EXPECT_EQ(p.EditsInstalled(), 4u);
  EXPECT_EQ(p.Counters().messagesNoRoom, 0u);
}

TEST(MessageOrder, ExternalClockTicksOnBangOnly) {
  const auto dir = std::filesystem::temp_directory_path() / "msd_test_message_order";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "osc.msd") << "dims 1\nmass a fixed 1 0\nmass m mobile 1 1\n"
                                      "link s a m 0.1 0\nposX m 2\n";
    std::ofstream(dir / "external.toml")
        << "[model]\ndims = 1\ntick_rate = \"external\"\nscript = \"osc.msd\"\n";
  }
  ScenePlayer p(LoadScene((dir / "external.toml").string()), 48000, kOrderTickFrames);
  Blocks(p, 100);
  EXPECT_EQ(p.Counters().ticks, 0u);
  EXPECT_EQ(p.MassValue(1, 0, 0), 2.0);
  for (int i = 0; i < 3; ++i) p.Apply(SceneCommand::Bang{});
  Blocks(p, 1);
  EXPECT_EQ(p.Counters().ticks, 3u);  // three bangs, three ticks
  EXPECT_LT(p.MassValue(1, 0, 0), 2.0);
  Blocks(p, 100);
  EXPECT_EQ(p.Counters().ticks, 3u);
}

TEST(MessageOrder, TheStateAtLoadIsMadeAtTheFirstEditAndIsTheOneLoaded) {
  // instruments/play/load_state.h: a player that is only played never makes its state at load. The
  // one the first edit makes, by building the scene again, is the one loaded, its load-time
  // messages included: a reset puts back what a fresh player starts from, bit for bit.
  const std::string script = std::string(kOrderChain) + "speedX c 0.05\nsetK l2 0.2\n";
  ScenePlayer fresh(Load("lazy-ref.msd", script), 48000, kOrderTickFrames);
  ScenePlayer live(Load("lazy.msd", script), 48000, kOrderTickFrames);
  Blocks(live, 50);
  EXPECT_FALSE(live.StateAtLoadMade());
  EXPECT_FALSE(SameBits(State(fresh, 5), State(live, 5)));  // it moved
  live.Apply(SceneCommand::Edit{live.PrepareEdit("restore")});
  EXPECT_TRUE(live.StateAtLoadMade());
  EXPECT_TRUE(SameBits(State(fresh, 5), State(live, 5)));
  Blocks(fresh, 50);
  Blocks(live, 50);
  EXPECT_TRUE(SameBits(State(fresh, 5), State(live, 5)));  // the links' too (setK l2)
}

TEST(MessageOrder, AScriptThatSchedulesAResetMakesItsStateAtLoadAtLoad) {
  // The audio thread meets that reset before any edit could make the state: it is made at load.
  const std::string script = std::string(kOrderChain) + "speedX c 0.05\nat 20 restore\n";
  ScenePlayer live(Load("lazy-scheduled.msd", script), 48000, kOrderTickFrames);
  ScenePlayer fresh(Load("lazy-scheduled-ref.msd", std::string(kOrderChain) + "speedX c 0.05\n"),
                    48000, kOrderTickFrames);
  EXPECT_TRUE(live.StateAtLoadMade());
  Blocks(live, 20);
  EXPECT_FALSE(SameBits(State(fresh, 5), State(live, 5)));
  Blocks(live, 1);  // tick 20: the reset, then the step
  Blocks(fresh, 1);
  EXPECT_TRUE(SameBits(State(fresh, 5), State(live, 5)));
}

}  // namespace
}  // namespace msd
