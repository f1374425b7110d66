// [scene] polyphony's copies laid out wide (engine/wide_model.h) against the loop over copies
// (PolyphonyLayout::kLoop): the same samples, bit for bit, for keys (1-D strings, plucked) and
// bell (a 3-D mesh, struck), through notes, the same note again, steals and their fades,
// releases, the sustain pedal, retuning (notes clamped above the playable range), CC bindings
// and copies that go free and start again. And CC bindings ([[cc]]) reach every copy: a note
// started after a CC sounds as one that was sounding when it came.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "instruments/play/polyphony.h"
#include "instruments/scene/scene.h"
#include "tests/instruments/instrument_render.h"

namespace msd::test {
namespace {

using Events = std::function<void(Polyphony&, int sample)>;

std::vector<float> PlayLayout(const SceneDef& d, PolyphonyLayout layout, int samples,
                              const Events& ev) {
  Polyphony p(d, kRate, layout);
  EXPECT_EQ(p.Wide(), layout == PolyphonyLayout::kAuto) << p.LayoutNote();
  std::vector<float> out;
  for (int i = 0; i < samples; ++i) {
    ev(p, i);
    float f[1] = {0.0f};
    p.Frame(f, 1);
    out.push_back(f[0]);
  }
  return out;
}

// A CC binding on `links` of the model's links from creation number `first` on, and on
// `extra` (-1: none), set from `lo` to `hi`.
void AddCc(SceneDef& d, int cc, CcParam param, double lo, double hi, int first, int links,
           int extra) {
  CcBinding b;
  b.cc = cc;
  b.param = param;
  for (int l = first; l < first + links; ++l) b.links.push_back(l);
  if (extra >= 0) b.links.push_back(extra);
  b.outMin = lo;
  b.outMax = hi;
  d.ccs.push_back(b);
}

// Notes in and out, more than there are copies (steals, with fades under way), the same note
// again, the pedal down across a release, a note far above the playable range, CCs.
void Busy(Polyphony& p, int i) {
  static const int kNotes[] = {48, 60, 55, 64, 67, 72, 60, 127, 50, 59};
  if (i % 1500 == 0 && i / 1500 < 10) p.NoteOn(kNotes[i / 1500], 60 + (i / 1500) * 6);
  if (i == 4000) p.Midi(0xB0, 64, 127);  // pedal down
  if (i == 5000) p.NoteOff(48);
  if (i == 5200) p.Midi(0x80, 60, 0);
  if (i == 7000) p.Midi(0xB0, 1, 90);  // K of the bound links
  if (i == 8000) p.Midi(0xB0, 64, 0);  // pedal up: the held notes release
  if (i == 9000) p.Midi(0xB0, 2, 30);  // D
  if (i == 11000) p.NoteOff(64);
  if (i == 16000)
    for (int n : {55, 67, 72, 127, 50, 59}) p.NoteOff(n);
}

// CC 1 sets K of 6 links in the middle of the model (a mesh's border links join fixed
// masses) around its value at load; CC 2 sets D of those and of the first hammer's contact
// link (created after the model's links), when there is one.
SceneDef WithCcs(const std::string& preset, int copies) {
  SceneDef d = LoadPresetDef(preset);
  d.polyphony = copies;
  d.gestures.clear();
  const Retuning r = Polyphony(d, kRate).Tuning();
  const double k = r.stiffness.at(0), dmp = r.damping.at(0);
  const int hammer = d.hammerLinks.empty() ? -1 : static_cast<int>(r.links.size());
  const int middle = static_cast<int>(r.links.size() / 2) - 3;
  AddCc(d, 1, CcParam::kStiffness, 0.5 * k, 1.5 * k, middle, 6, -1);
  AddCc(d, 2, CcParam::kDamping, 0.0, 4.0 * dmp + 1e-4, middle, 6, hammer);
  return d;
}

void ExpectSameSamples(const SceneDef& d, int samples) {
  const std::vector<float> wide = PlayLayout(d, PolyphonyLayout::kAuto, samples, Busy);
  const std::vector<float> loop = PlayLayout(d, PolyphonyLayout::kLoop, samples, Busy);
  ASSERT_EQ(wide.size(), loop.size());
  double peak = 0;
  for (std::size_t i = 0; i < wide.size(); ++i) {
    ASSERT_EQ(wide[i], loop[i]) << "sample " << i;
    peak = std::max(peak, std::abs(static_cast<double>(wide[i])));
  }
  EXPECT_GT(peak, 1e-3);  // it sounded
}

TEST(PolyphonyWide, KeysSameSamplesAsTheLoopOverCopies) {
  ExpectSameSamples(WithCcs("keys", 4), 24000);
}

TEST(PolyphonyWide, BellSameSamplesAsTheLoopOverCopies) {
  ExpectSameSamples(WithCcs("bell", 4), 24000);
}

TEST(PolyphonyWide, TheComparisonSeesOneEventChanged) {
  // The check above can fail: one velocity changed is other samples.
  const SceneDef d = WithCcs("bell", 4);
  const std::vector<float> a = PlayLayout(d, PolyphonyLayout::kAuto, 6000, Busy);
  const std::vector<float> b = PlayLayout(d, PolyphonyLayout::kLoop, 6000, [](Polyphony& p, int i) {
    if (i == 1500) return p.NoteOn(60, 67);
    Busy(p, i);
  });
  EXPECT_NE(a, b);
}

TEST(PolyphonyWide, ACcReachesCopiesThatStartLater) {
  for (const char* preset : {"keys", "bell"}) {
    const SceneDef d = WithCcs(preset, 4);
    auto ccThenNote = [](Polyphony& p, int i) {
      if (i == 0) p.Midi(0xB0, 1, 100), p.NoteOn(62, 100);
    };
    auto noteThenCc = [](Polyphony& p, int i) {
      if (i == 0) p.NoteOn(62, 100), p.Midi(0xB0, 1, 100);
    };
    auto noCc = [](Polyphony& p, int i) {
      if (i == 0) p.NoteOn(62, 100);
    };
    for (PolyphonyLayout layout : {PolyphonyLayout::kAuto, PolyphonyLayout::kLoop}) {
      const std::vector<float> a = PlayLayout(d, layout, 4800, ccThenNote);
      EXPECT_EQ(a, PlayLayout(d, layout, 4800, noteThenCc)) << preset;
      EXPECT_NE(a, PlayLayout(d, layout, 4800, noCc)) << preset;  // the CC changed the sound
    }
  }
}

}  // namespace
}  // namespace msd::test
