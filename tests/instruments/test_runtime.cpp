// The runtime behind the player (issue 25): a [scene] polyphony scene obeys its commands or
// refuses them with a counted reason (finding 2, issue 28's H05); edits stay bounded
// (finding 4, H08); a tick observer keeps the audio-rate batch path (finding 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "engine/msd_message.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

constexpr int kRuntimeBlock = 256;

std::shared_ptr<const Scene> Keys() {
  return LoadScene(SourcePath("presets/keys/keys.toml"));
}

// `seconds` of a player's output (all channels, interleaved).
std::vector<float> Play(ScenePlayer& p, double seconds) {
  std::vector<float> all, out(kRuntimeBlock * p.Channels());
  for (int n = static_cast<int>(seconds * kRate); n > 0; n -= kRuntimeBlock) {
    const int frames = std::min(n, kRuntimeBlock);
    p.Process({}, out, frames);
    all.insert(all.end(), out.begin(), out.begin() + frames * p.Channels());
  }
  return all;
}

double LargestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max(d, std::abs(static_cast<double>(a[i]) - b[i]));
  return d;
}

// Plays keys (notes from 0.05 s) for 0.2 s, applies `command` to one of two players, and
// returns how far their next 0.2 s apart are.
template <typename F>
double ChangeAfter(F&& command) {
  ScenePlayer plain(Keys(), kRate, kRuntimeBlock), changed(Keys(), kRate, kRuntimeBlock);
  Play(plain, 0.2);
  Play(changed, 0.2);
  command(changed);
  return LargestDifference(Play(plain, 0.2), Play(changed, 0.2));
}

// The sounding copies' output is of the order of 0.1; a command that reaches them changes it
// by far more than rounding, one that is dropped changes nothing (0).
constexpr double kRuntimeHeard = 1e-4;

TEST(PolyphonyCommands, ForcePositionAndStiffnessEditsReachTheSoundingCopies) {
  EXPECT_GT(ChangeAfter(
                [](ScenePlayer& p) { p.Apply(SceneCommand::Edit{p.PrepareEdit("forceX 5 0.5")}); }),
            kRuntimeHeard);
  EXPECT_GT(
      ChangeAfter([](ScenePlayer& p) { p.Apply(SceneCommand::Edit{p.PrepareEdit("posX 7 6.5")}); }),
      kRuntimeHeard);
  EXPECT_GT(ChangeAfter([](ScenePlayer& p) {
              p.Apply(SceneCommand::Edit{p.PrepareEdit("setK spring 0.05")});
            }),
            kRuntimeHeard);
}

TEST(PolyphonyCommands, GrabAndLinkGroupReachTheSoundingCopies) {
  EXPECT_GT(ChangeAfter([](ScenePlayer& p) {
              SceneCommand::Grab g;
              g.mass = 8;
              g.point.at[0] = 8.3f;
              g.point.axes[1] = g.point.axes[2] = -1;
              p.Apply(g);
            }),
            kRuntimeHeard);
  EXPECT_GT(ChangeAfter([](ScenePlayer& p) {
              ASSERT_FALSE(p.LinkGroups().empty());
              p.Apply(SceneCommand::SetLinkGroup{0, CcParam::kDamping, 0.05f});
            }),
            kRuntimeHeard);
}

TEST(PolyphonyCommands, ACommandTheCopiesCannotTakeIsRefusedAndCounted) {
  ScenePlayer p(Keys(), kRate, kRuntimeBlock);
  Play(p, 0.1);
  EXPECT_THROW(p.PrepareEdit("deleteMass 3"), ScriptError);
  EXPECT_THROW(p.PrepareEdit("setFixed 4"), ScriptError);
  p.Apply(SceneCommand::SetTickRate{400});
  p.Apply(SceneCommand::Bang{});
  p.Apply(SceneCommand::SetIntegrator{IntegratorKind::kMsd, 2});
  const SceneCounters c = p.Counters();
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kPolyEdit)], 2u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kPolyTickRate)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kPolyBang)], 1u);
  EXPECT_EQ(c.refused[static_cast<int>(Refusal::kPolyIntegrator)], 1u);
  EXPECT_EQ(c.commandsRefused, 5u);
  EXPECT_STRNE(RefusalText(Refusal::kPolyEdit), "");
}

// `get` on a polyphonic scene (H05's last part): the masses answer from the newest sounding
// copy, not from the model at rest the copies were made from (which is never ticked, so its
// answers never changed); what the copies cannot answer is refused and counted.
struct MassAnswers final : MsdAnswerSink {
  std::vector<double> values;  // every answer's values, in order
  void Answer(const MsdOp&, int, const std::string&, const double* v, int n) override {
    values.insert(values.end(), v, v + n);
  }
};

TEST(PolyphonyCommands, GetAnswersTheSoundingCopyAndRefusesWhatItCannot) {
  ScenePlayer p(Keys(), kRate, kRuntimeBlock);
  const MsdOp positions = p.ResolveAnswers(ParseMsdText("get massesPos", p.Dims())).at(0);
  const MsdOp one = p.ResolveAnswers(ParseMsdText("get massesSpeeds 8", p.Dims())).at(0);
  MassAnswers atRest, speedAtRest;
  p.Answer(positions, atRest);
  p.Answer(one, speedAtRest);
  Play(p, 0.3);  // the preset's demo notes start at 0.05 s
  MassAnswers playing, speed;
  p.Answer(positions, playing);
  p.Answer(one, speed);
  ASSERT_EQ(playing.values.size(), atRest.values.size());
  EXPECT_GT(LargestDifference(std::vector<float>(playing.values.begin(), playing.values.end()),
                              std::vector<float>(atRest.values.begin(), atRest.values.end())),
            1e-6);
  ASSERT_EQ(speed.values.size(), 1u);
  EXPECT_NE(speed.values[0], speedAtRest.values.at(0));
  EXPECT_THROW(p.ResolveAnswers(ParseMsdText("get linksLengths", p.Dims())), ScriptError);
  EXPECT_NE(p.GetRefusal(ParseMsdText("get linksPos", p.Dims())), "");
  EXPECT_EQ(p.GetRefusal(ParseMsdText("get massesForces", p.Dims())), "");
  EXPECT_EQ(p.Counters().refused[static_cast<int>(Refusal::kPolyGet)], 2u);
  // msd's flat list and infosL read the model, not a copy: refused too (issue 26's forms).
  EXPECT_THROW(p.ResolveAnswers(ParseMsdText("massesPosL", p.Dims())), ScriptError);
  EXPECT_NE(p.GetRefusal(ParseMsdText("infosL", p.Dims())), "");
  EXPECT_EQ(p.Counters().refused[static_cast<int>(Refusal::kPolyGet)], 4u);
}

// A scripted force gesture on a polyphonic scene is played by its copies (it was skipped).
TEST(PolyphonyCommands, ForceGestureIsPlayed) {
  SceneDef d = LoadPresetDef("keys");
  SceneDef pushed = d;
  GestureDef g;
  g.kind = GestureDef::Kind::kForce;
  g.tick = static_cast<std::int64_t>(0.1 * kRate);
  g.mass = 6;
  g.value = 0.5;
  pushed.gestures.push_back(g);
  std::stable_sort(pushed.gestures.begin(), pushed.gestures.end(),
                   [](const GestureDef& a, const GestureDef& b) { return a.tick < b.tick; });
  ScenePlayer plain(std::make_shared<Scene>(d), kRate, kRuntimeBlock);
  ScenePlayer withForce(std::make_shared<Scene>(pushed), kRate, kRuntimeBlock);
  EXPECT_GT(LargestDifference(Play(plain, 0.3), Play(withForce, 0.3)), kRuntimeHeard);
}

// ---- Bounded edits (finding 4, H08) ---------------------------------------------------

std::shared_ptr<const Scene> Chain() {
  return std::make_shared<const Scene>(LoadSceneText(
      "[model]\ndims = 1\ntick_rate = 1000\nreserve_masses = 4\n[[generate]]\ntype = \"chain\"\n"
      "name = \"c\"\ncount = 10\nlink = { name = \"k\", stiffness = 0.1 }\n",
      "chain.toml"));
}

void Blocks(ScenePlayer& p, int n) {
  std::vector<float> out(64 * p.Channels());
  for (int b = 0; b < n; ++b) p.Process({}, out, 64);
}

// 2,000 parameter edits: none compiles a plan, and what a resync would replay stays under
// the rebase bound (on b099232 the log held all 2,000 and a resync replayed them all).
TEST(BoundedEdits, ParameterEditsCompileNoPlanAndTheLogStaysBounded) {
  ScenePlayer p(Chain(), 48000, 64);
  constexpr int kEdits = 2000;
  std::size_t longest = 0;
  for (int i = 0; i < kEdits; ++i) {
    SceneEdit* e = p.PrepareEdit("setK k " + std::to_string(0.1 + 1e-5 * i));
    p.Apply(SceneCommand::Edit{e});
    Blocks(p, 1);
    p.CollectEdits();
    longest = std::max(longest, p.EditReplayLength());
  }
  EXPECT_EQ(p.EditsWithoutPlan(), static_cast<std::uint64_t>(kEdits));
  EXPECT_EQ(p.EditsInstalled(), static_cast<std::uint64_t>(kEdits));
  EXPECT_LE(longest, 64u);  // EditMailbox::kRebaseAfter
  EXPECT_GE(p.CopyRebases(), static_cast<std::uint64_t>(kEdits / 64 - 1));
  // A structural edit still compiles its plan, and installs it.
  p.Apply(SceneCommand::Edit{p.PrepareEdit("setFixed 4")});
  Blocks(p, 1);
  p.CollectEdits();
  EXPECT_EQ(p.EditsWithoutPlan(), static_cast<std::uint64_t>(kEdits));
  EXPECT_EQ(p.EditsInstalled(), static_cast<std::uint64_t>(kEdits) + 1);
}

// After rebases, a cancelled edit resyncs the copy from the new base: it forgets the
// cancelled edit and keeps the others, and the live model and a scheduled run agree.
TEST(BoundedEdits, AResyncFromTheRebasedCopyKeepsEveryLiveEdit) {
  ScenePlayer p(Chain(), 48000, 64);
  for (int i = 0; i < 200; ++i) {
    p.Apply(SceneCommand::Edit{p.PrepareEdit("forceX 5 " + std::to_string(1e-4 * (i % 7)))});
    Blocks(p, 1);
    p.CollectEdits();
  }
  ASSERT_GE(p.CopyRebases(), 1u);
  p.Apply(SceneCommand::Edit{p.PrepareEdit("deleteLink 2")});
  p.Apply(SceneCommand::Edit{p.PrepareEdit("mass extra mobile 1 20")});
  Blocks(p, 1);
  p.CollectEdits();
  EXPECT_EQ(p.EditedElements(), 10u + 9u - 1u + 1u);
  SceneEdit* cancelled = p.PrepareEdit("deleteMass 7");
  EXPECT_EQ(p.EditedElements(), 10u + 9u - 1u + 1u - 1u - 2u);  // mass 7 and its two links
  const std::uint64_t resyncs = p.CopyResyncs();
  p.CancelEdit(cancelled);
  EXPECT_EQ(p.CopyResyncs(), resyncs + 1);
  EXPECT_EQ(p.EditedElements(), 10u + 9u - 1u + 1u);  // from the base: the live edits kept
  // The copy resolves the kept edits' names: the new mass is there, link 2 is not.
  EXPECT_NO_THROW(p.PrepareEdit("forceX extra 0.1"));
  EXPECT_THROW(p.PrepareEdit("setK 2 0.2"), ScriptError);
}

// Issue 28's H09: after a creation is refused for room, the copy's room is still the live
// model's, so a creation the copy takes is one the live model takes too (none is accepted
// and then refused on the audio thread, rebuilding its plan there).
TEST(BoundedEdits, ARoomRefusalLeavesTheCopysRoomTheLiveModels) {
  ScenePlayer p(std::make_shared<const Scene>(
                    LoadSceneText("[model]\ndims = 1\ntick_rate = 1000\nreserve_masses = 2\n"
                                  "reserve_links = 2\n[[mass]]\nname = \"a\"\nmobile = false\n"
                                  "[[mass]]\nname = \"b\"\nposition = [1]\n",
                                  "room.toml")),
                48000, 64);
  const auto edit = [&p](const std::string& text) {
    SceneEdit* e = p.PrepareEdit(text);
    p.Apply(SceneCommand::Edit{e});
    Blocks(p, 1);
    p.CollectEdits();
  };
  edit("link l1 a b 0.1 0");
  edit("link l2 a b 0.1 0");
  EXPECT_THROW(p.PrepareEdit("link l3 a b 0.1 0"), ScriptError);
  edit("mass m9 mobile 1 2");
  edit("mass m8 mobile 1 3");
  EXPECT_THROW(p.PrepareEdit("mass m7 mobile 1 4"), ScriptError);
  EXPECT_THROW(p.PrepareEdit("link l4 a m9 0.1 0"), ScriptError);
  const SceneCounters c = p.Counters();
  EXPECT_EQ(c.messagesApplied, 4u);
  EXPECT_EQ(c.messagesNoRoom, 0u);
  EXPECT_EQ(p.EditsInstalled(), 4u);
  EXPECT_EQ(p.EditedElements(), 2u + 2u + 2u);
}

// ---- The observer keeps the batch path (finding 5) ------------------------------------

TEST(TickObserver, AnIntervalKeepsTheAudioRateBatchPathAndTheSamples) {
  ScenePlayer plain(LoadScene("string"), kRate, kRuntimeBlock),
      observed(LoadScene("string"), kRate, kRuntimeBlock);
  std::vector<std::int64_t> seen;
  seen.reserve(1000);
  observed.SetTickObserver([&seen](const ScenePlayer& p) { seen.push_back(p.Ticks()); }, 64);
  const std::vector<float> a = Play(plain, 0.5), b = Play(observed, 0.5);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  const SceneCounters c = observed.Counters();
  EXPECT_EQ(seen.size(), c.ticks / 64);
  for (std::int64_t t : seen) EXPECT_EQ(t % 64, 0);
  // Every tick but the observed ones (and those of the preset's gestures) ran batched.
  EXPECT_GT(c.ticksBatched, c.ticks * 9 / 10);
  EXPECT_GT(plain.Counters().ticksBatched, c.ticks * 9 / 10);
}

// ---- One gate (finding 3) -------------------------------------------------------------

// The gate's transaction: a posted edit runs; one the queue refuses is taken back from the
// copy (the model as edits leave it is as before), and one past the tick budget is refused
// with the budget's line and taken back too.
TEST(CommandGate, PreparesPostsAndTakesBackWhatIsRefused) {
  ScenePlayer p(Chain(), 48000, 64);
  bool open = true;
  CommandGate gate(p, [&](const SceneCommand& c, std::int64_t) {
    if (!open) return false;
    p.Apply(c);
    return true;
  });
  EXPECT_EQ(gate.Edit("mass extra mobile 1 20"), "");
  Blocks(p, 1);
  p.CollectEdits();
  EXPECT_EQ(p.EditedElements(), 20u);
  open = false;
  EXPECT_EQ(gate.Edit("deleteMass 3"), CommandGate::kQueueFull);
  EXPECT_EQ(p.EditedElements(), 20u);  // the copy forgot it
  EXPECT_THROW(gate.Edit("nosuchverb 1"), ScriptError);
  open = true;
  // A budget that affords no larger model: a creation is refused with its line, taken back.
  TickCost dear;
  dear.secondsPerEvaluation = 1.0;  // a second an evaluation: nothing larger is affordable
  dear.elements = 20;
  TickBudget budget = TickBudget::Of(p, dear);
  budget.SetElements(20);
  gate.SetPlayer(p, budget);
  const std::string why = gate.Edit("mass more mobile 1 21");
  EXPECT_NE(why.find("edit"), std::string::npos) << why;
  EXPECT_EQ(p.EditedElements(), 20u);
  EXPECT_NE(gate.Scene(SceneCommand::SetTickRate{48000}), "");  // over the budget
  EXPECT_EQ(gate.Scene(SceneCommand::ControlChange{1, 64}), "");
}

}  // namespace
}  // namespace msd::test
