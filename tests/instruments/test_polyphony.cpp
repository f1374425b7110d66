// [scene] polyphony (instruments/play/polyphony.h, retune.h): allocation and steals, the steal
// fade and the release without clicks, the sustain pedal, idle copies, the load-time notes,
// and every note of the playable range within 1 cent by the order-2 fit of the accuracy study.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/analysis/fit.h"
#include "instruments/play/polyphony.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

SceneDef Keys(int polyphony) {
  SceneDef d = LoadPresetDef("keys");
  d.polyphony = polyphony;
  d.gestures.clear();
  return d;
}

// `samples` frames of a polyphony's mono output.
std::vector<double> Play(Polyphony& p, int samples) {
  std::vector<double> out;
  for (int i = 0; i < samples; ++i) {
    float f[1] = {0.0f};
    p.Frame(f, 1);
    out.push_back(f[0]);
  }
  return out;
}

double Peak(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double m = 0;
  for (std::size_t i = from; i < to && i < x.size(); ++i) m = std::max(m, std::abs(x[i]));
  return m;
}

TEST(Polyphony, FreeCopiesFirstThenStealsTheOldest) {
  const SceneDef d = Keys(3);
  Polyphony p(d, kRate);
  EXPECT_EQ(p.Copies(), 3);
  for (int n : {60, 62, 64}) {
    p.NoteOn(n, 100);
    Play(p, 10);
  }
  EXPECT_EQ(p.Sounding(), 3);
  EXPECT_EQ(p.Counters().steals, 0u);
  const int oldest = p.CopyOfNote(60);
  p.NoteOn(65, 100);  // steals 60's copy, which fades first
  EXPECT_EQ(p.Counters().steals, 1u);
  EXPECT_EQ(p.CopyOfNote(60), -1);
  EXPECT_EQ(p.CopyOfNote(65), -1);  // still fading
  Play(p, static_cast<int>(Polyphony::kFadeSeconds * kRate) + 1);
  EXPECT_EQ(p.CopyOfNote(65), oldest);
  EXPECT_GE(p.CopyOfNote(62), 0);
  EXPECT_GE(p.CopyOfNote(64), 0);
}

// "No step larger than the signal's own largest sample-to-sample change before the event."
TEST(Polyphony, StealFadesWithoutAClick) {
  const SceneDef d = Keys(1);
  Polyphony p(d, kRate);
  p.NoteOn(72, 127);
  std::vector<double> y = Play(p, 4800);
  double before = LargestStep(y, y.size() - 2400, y.size());
  // Steal where the sound is loud, so that a cut would click.
  for (int i = 0; i < 2000 && std::abs(y.back()) < 3.0 * before; ++i) y.push_back(Play(p, 1)[0]);
  const std::size_t event = y.size();
  before = LargestStep(y, event - 2400, event);
  p.NoteOn(60, 127);  // the only copy is stolen
  const std::vector<double> after = Play(p, static_cast<int>(Polyphony::kFadeSeconds * kRate));
  y.insert(y.end(), after.begin(), after.end());
  EXPECT_GT(before, 0.0);
  EXPECT_LE(LargestStep(y, event, y.size()), before);
  // A cut instead of a fade would have clicked: the sound at the event is many such steps.
  EXPECT_GT(std::abs(y[event - 1]), 2.0 * before);
  EXPECT_LT(std::abs(y.back()), 2.0 * before);  // faded to almost nothing
}

TEST(Polyphony, ReleaseDampsWithoutAClick) {
  const SceneDef d = Keys(2);
  Polyphony held(d, kRate), released(d, kRate);
  for (Polyphony* p : {&held, &released}) p->NoteOn(60, 127);
  std::vector<double> y = Play(released, 9600);
  Play(held, 9600);
  const std::size_t event = y.size();
  const double before = LargestStep(y, event - 2400, event);
  released.NoteOff(60);
  const double rel = d.notes[0].releaseTicks / kRate;  // seconds
  const int span = static_cast<int>(3 * rel * kRate);
  const std::vector<double> after = Play(released, span);
  const std::vector<double> still = Play(held, span);
  y.insert(y.end(), after.begin(), after.end());
  EXPECT_LE(LargestStep(y, event, event + 480), before);
  // Three release times later, the released note has fallen by about e^-3 against the held.
  const double ratio = Peak(after, span - 2400, span) / Peak(still, span - 2400, span);
  EXPECT_LT(ratio, 0.15);
  EXPECT_GT(ratio, 0.0);
}

TEST(Polyphony, SustainPedalHoldsReleasedNotesUntilLifted) {
  const SceneDef d = Keys(2);
  Polyphony pedal(d, kRate), plain(d, kRate);
  for (Polyphony* p : {&pedal, &plain}) {
    p->NoteOn(60, 127);
    Play(*p, 4800);
  }
  pedal.Sustain(true);
  for (Polyphony* p : {&pedal, &plain}) p->NoteOff(60);
  const int span = static_cast<int>(3 * d.notes[0].releaseTicks);
  const std::vector<double> a = Play(pedal, span), b = Play(plain, span);
  EXPECT_GT(Peak(a, span - 2400, span), 5.0 * Peak(b, span - 2400, span));
  pedal.Sustain(false);
  const std::vector<double> c = Play(pedal, span);
  EXPECT_LT(Peak(c, span - 2400, span), 0.15 * Peak(a, span - 2400, span));
}

TEST(Polyphony, ReleasedCopiesFallSilentAndCostNothing) {
  const SceneDef d = Keys(4);
  Polyphony p(d, kRate);
  p.NoteOn(60, 127);
  p.NoteOn(67, 127);
  EXPECT_EQ(p.Sounding(), 2);
  Play(p, 480);
  p.NoteOff(60);
  p.NoteOff(67);
  Play(p, static_cast<int>(40 * d.notes[0].releaseTicks));
  EXPECT_EQ(p.Sounding(), 0);  // free again: Frame no longer ticks them
}

TEST(Polyphony, LoadNotesTellTheRangeOrWhyUntuned) {
  const SceneDef keys = Keys(4);
  Polyphony tuned(keys, kRate);
  EXPECT_TRUE(tuned.Tuning().tuned);
  EXPECT_NE(
      tuned.LoadNote().find("playable up to note " + std::to_string(tuned.Tuning().highestNote)),
      std::string::npos);
  // The highest note is the last one with s·λ_max < 4.
  const Retuning& r = tuned.Tuning();
  EXPECT_LT(StiffnessScale(r, r.highestNote, kRate) * r.lambdaMax, 4.0);
  EXPECT_GE(StiffnessScale(r, r.highestNote + 1, kRate) * r.lambdaMax, 4.0);
  // Above it, notes are clamped to it (and counted).
  EXPECT_EQ(tuned.PlayedNote(r.highestNote + 5), r.highestNote);
  tuned.NoteOn(r.highestNote + 5, 100);
  EXPECT_EQ(tuned.Counters().clamped, 1u);
  EXPECT_EQ(tuned.Counters().firstClamped, r.highestNote + 5);
  // The membrane's links damp to ground, which the modal analysis does not take.
  SceneDef membrane = LoadPresetDef("membrane");
  membrane.polyphony = 2;
  Polyphony untuned(membrane, kRate);
  EXPECT_FALSE(untuned.Tuning().tuned);
  EXPECT_NE(untuned.LoadNote().find("untuned"), std::string::npos);
  EXPECT_EQ(untuned.PlayedNote(127), 127);
}

// The lowest mode's coordinate q = Σ φ M (x − rest) of the copy playing `note`, fitted by the
// order-2 fit (engine/analysis/fit.h): its ω against the note's.
double FitLowest(const SceneDef& d, int note) {
  Polyphony p(d, kRate);
  const Retuning& r = p.Tuning();
  p.NoteOn(note, 100);
  const int copy = p.CopyOfNote(note);
  const double omega = NoteOmega(note, kRate);
  const int ticks = std::max(512, static_cast<int>(8 * 2 * std::numbers::pi / omega));
  std::vector<double> q;
  for (int t = 0; t < ticks; ++t) {
    float f[1] = {0.0f};
    p.Frame(f, 1);
    double v = 0;
    for (std::size_t i = 0; i < r.modeMass.size(); ++i)
      v += r.modeWeight[i] *
           (p.CopyModel(copy).MassValue(r.modeMass[i], r.modeAxis[i], 0) - r.modeRest[i]);
    q.push_back(v);
  }
  const analysis::OscillationFit fit = analysis::FitOscillation(q);
  EXPECT_TRUE(fit.oscillates) << note;
  return fit.omega;
}

double CentsOff(const SceneDef& d, int note) {
  return 1200.0 * std::log2(FitLowest(d, note) / NoteOmega(note, kRate));
}

TEST(PolyphonyTuning, EveryPlayableNoteWithinOneCent) {
  const SceneDef d = Keys(1);
  const int top = Polyphony(d, kRate).Tuning().highestNote;
  ASSERT_GT(top, 80);
  double worst = 0;
  for (int note = 21; note <= top; ++note) {
    const double c = CentsOff(d, note);
    EXPECT_LT(std::abs(c), 1.0) << "note " << note;
    worst = std::max(worst, std::abs(c));
  }
  std::cout << "[tuning] keys, notes 21.." << top << ": worst " << worst << " cent\n";
}

TEST(PolyphonyTuning, RetuneFalsePlaysTheModelAsLoaded) {
  SceneDef d = Keys(1);
  d.notes[0].retune = false;
  const Retuning r = Polyphony(d, kRate).Tuning();
  // Untuned, the lowest mode stays where the model has it: 2 (1 − cos ω) = λ₁ as loaded.
  const double loaded = std::acos(1.0 - r.lambda1 / 2.0);
  EXPECT_LT(std::abs(1200.0 * std::log2(FitLowest(d, 69) / loaded)), 1.0);
  EXPECT_GT(std::abs(1200.0 * std::log2(loaded / NoteOmega(69, kRate))), 50.0);
  EXPECT_EQ(Polyphony(d, kRate).PlayedNote(127), 127);  // no clamping either
}

}  // namespace
}  // namespace msd::test
