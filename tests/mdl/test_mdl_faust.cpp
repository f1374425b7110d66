// .mdl models of ours (tests/mdl/data) beside the same models written by hand with Faust's
// mi.lib, compiled by the installed `faust -double` at build time (CMakeLists.txt): the
// positions and forces agree to 1e-9 of the peak, sample for sample, and one changed
// parameter in the .mdl breaks that (docs/mdl.md).
#define FAUSTFLOAT double  // faust -double: double buffers as well as double arithmetic
#include <faust/dsp/dsp.h>
#include <faust/gui/UI.h>
#include <faust/gui/meta.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "faust_clipped.h"    // generated: class Faust_clipped
#include "faust_contact.h"    // generated: class Faust_contact
#include "faust_linear.h"     // generated: class Faust_linear
#include "faust_meshes.h"     // generated: class Faust_meshes
#include "faust_nonlinear.h"  // generated: class Faust_nonlinear
#include "faust_strings.h"    // generated: class Faust_strings
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/mdl_writer.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "render/default_note.h"
#include "render/offline_render.h"

namespace msd {
namespace {

using Channels = std::vector<std::vector<double>>;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Faust twin for `samples` samples, each input an impulse of `force` at sample `at`.
Channels RunFaust(dsp& d, int samples, int at, double force) {
  d.init(48000);
  const int ins = d.getNumInputs(), outs = d.getNumOutputs();
  Channels in(ins, std::vector<double>(samples, 0.0)), out(outs, std::vector<double>(samples));
  for (auto& c : in)
    if (at >= 0 && at < samples) c[at] = force;
  std::vector<double*> ip, op;
  for (auto& c : in) ip.push_back(c.data());
  for (auto& c : out) op.push_back(c.data());
  d.compute(samples, ip.data(), op.data());
  return out;
}

// Our side: the .mdl as loaded for `render`, its model ticked in double; a note (velocity
// 127) at tick `at` gives its frcInputs their impulse, as the player's [[note]] does. Sample
// n is each output mic's value after n + 1 ticks, the player's convention (docs/scenes.md)
// and mi.lib's (a mass's output at n is x[n + 1] of our scheme). A channel is the sum of its
// mics times their gains (a point between a macro's masses: its masses' weights).
Channels RunOurs(const SceneDef& def, int samples, int at) {
  Model<double> model = BuildSceneModel<double>(def, def.integrator, def.substeps);
  Channels out(static_cast<size_t>(def.channels), std::vector<double>(samples));
  for (int n = 0; n < samples; ++n) {
    if (n == at)
      for (const NoteBinding& b : def.notes)
        for (int id : b.masses) model.AddForce(model.MassIndexOfId(id), 0, b.force);
    model.Step();
    for (const ListenDef& l : def.listens) {
      const int m = model.MassIndexOfId(l.mass);
      const double v = l.what == ListenWhat::kForce ? model.Force(m, 0) : model.Position(m, 0);
      out[static_cast<size_t>(l.channel)][n] += l.gain * v;
    }
  }
  return out;
}

struct Difference {
  double peak = 0, worst = 0;
  int channel = -1, first = -1;  // where the two first part by more than 1e-12
};

Difference Compare(const Channels& ours, const Channels& ref) {
  Difference d;
  EXPECT_EQ(ours.size(), ref.size());
  for (size_t c = 0; c < std::min(ours.size(), ref.size()); ++c)
    for (size_t n = 0; n < ref[c].size(); ++n) {
      d.peak = std::max(d.peak, std::abs(ref[c][n]));
      d.worst = std::max(d.worst, std::abs(ours[c][n] - ref[c][n]));
      if (std::abs(ours[c][n] - ref[c][n]) > 1e-12 && (d.first < 0 || int(n) < d.first)) {
        d.first = static_cast<int>(n);
        d.channel = static_cast<int>(c);
      }
    }
  return d;
}

const std::string kData = MSD_MDL_DATA;
constexpr int kSamples = 48000;

TEST(MdlFaust, LinearModulesMatchMiLibSampleForSample) {
  const std::string path = kData + "/linear.mdl";
  const SceneDef def = SceneFromMdlFile(path, 48000);
  ASSERT_EQ(def.listens.size(), 3u);  // out1, out2, out3: one channel each, in file order
  EXPECT_EQ(def.channels, 3);
  Faust_linear faust;
  const Difference d = Compare(RunOurs(def, kSamples, 100), RunFaust(faust, kSamples, 100, 1.0));
  EXPECT_GT(d.peak, 0.01);  // it moved
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak;
}

// A contact is not smooth: the rounding of Faust's rearranged arithmetic (1e-17) grows at
// each impact. This model's bounces are damped enough that it stays below 1e-9 of the peak
// over the second (1.2e-10 measured); a lively one drifts further (docs/mdl.md).
TEST(MdlFaust, ContactMatchesMiLibCollision) {
  const SceneDef def = SceneFromMdlFile(kData + "/contact.mdl", 48000);
  Faust_contact faust;
  const Channels ours = RunOurs(def, kSamples, -1);
  const Channels ref = RunFaust(faust, kSamples, -1, 0.0);
  const Difference d = Compare(ours, ref);
  // It met the contact: a went up at 0.02 a tick and turned back near 0.1.
  const double top = *std::max_element(ours[0].begin(), ours[0].end());
  EXPECT_GT(top, 0.1);
  EXPECT_LT(top, 0.2);
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak;
}

// nlPluck, nlSpring2, nlBow and nlSpring3 (engine/signed_link.h) against mi.lib's nlPluck,
// nlSpringDamper2, nlBow (type 0) and nlSpringDamper3.
TEST(MdlFaust, NonlinearInteractionsMatchMiLib) {
  const SceneDef def = SceneFromMdlFile(kData + "/nonlinear.mdl", 48000);
  Faust_nonlinear faust;
  const Channels ours = RunOurs(def, kSamples, -1);
  const Channels ref = RunFaust(faust, kSamples, -1, 0.0);
  for (int c = 1; c < 4; ++c)  // each of c, d, e moved
    EXPECT_GT(*std::max_element(ours[c].begin(), ours[c].end()), 1e-4) << c;
  const Difference d = Compare(ours, ref);
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak;
}

// Our side and the twin of `file` (a model of tests/mdl/data): the models played by a note
// (linear, clipped, strings, meshes) take it at sample 100, velocity 127.
Difference AgainstTwin(const std::string& file, const SceneDef& def) {
  std::unique_ptr<dsp> twin;
  int at = 100;
  if (file == "linear.mdl") {
    twin = std::make_unique<Faust_linear>();
  } else if (file == "clipped.mdl") {
    twin = std::make_unique<Faust_clipped>();
  } else if (file == "strings.mdl") {
    twin = std::make_unique<Faust_strings>();
  } else if (file == "meshes.mdl") {
    twin = std::make_unique<Faust_meshes>();
  } else {
    twin = file == "contact.mdl" ? std::unique_ptr<dsp>(std::make_unique<Faust_contact>())
                                 : std::make_unique<Faust_nonlinear>();
    at = -1;
  }
  return Compare(RunOurs(def, kSamples, at), RunFaust(*twin, kSamples, at, 1.0));
}

// nlSpringDamper, nlContact and the smooth nlBow (kSignedClipped, kSignedBowSmooth:
// engine/signed_link.h) against mi.lib's nlSpringDamperClipped, nlCollisionClipped and nlBow
// of type 1. The clipped kinds are not smooth at the clipping point (mi.lib's force jumps
// there): the rounding of Faust's rearranged arithmetic could tip one sample across it; over
// this second it did not (the largest difference measured: docs/mdl.md).
TEST(MdlFaust, ClippedInteractionsMatchMiLib) {
  const SceneDef def = SceneFromMdlFile(kData + "/clipped.mdl", 48000);
  Faust_clipped faust;
  const Channels ours = RunOurs(def, kSamples, 100);
  // a swung past the clipping point of its spring (|x| > sqrt(Kup - K) / Q = 0.138) and
  // through its cubic part (each time it crossed 0); b met a (a - b > 0.3); d was bowed.
  int clipped = 0, cubic = 0;
  for (double a : ours[0]) (std::abs(a) > 0.138 ? clipped : cubic) += a != 0;
  EXPECT_GT(clipped, 1000);
  EXPECT_GT(cubic, 1000);
  EXPECT_GT(*std::max_element(ours[1].begin(), ours[1].end()), 1e-3);
  EXPECT_GT(*std::max_element(ours[2].begin(), ours[2].end()), 1e-4);
  const Difference d = Compare(ours, RunFaust(faust, kSamples, 100, 1.0));
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak << " worst " << d.worst << " from sample "
                                    << d.first << " of channel " << d.channel;
}

// The string macros (string, stiffString with its bending term, chain with Zo) and points
// between their masses, against the same written out with mi.lib.
TEST(MdlFaust, StringMacrosMatchMiLib) {
  const SceneDef def = SceneFromMdlFile(kData + "/strings.mdl", 48000);
  ASSERT_EQ(def.channels, 4);
  const Difference d = AgainstTwin("strings.mdl", def);
  EXPECT_GT(d.peak, 0.01);
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak << " worst " << d.worst << " from sample "
                                    << d.first << " of channel " << d.channel;
}

// The mesh macros (mesh, closedMesh, cornerMesh) and points among four of their masses.
TEST(MdlFaust, MeshMacrosMatchMiLib) {
  const SceneDef def = SceneFromMdlFile(kData + "/meshes.mdl", 48000);
  ASSERT_EQ(def.channels, 4);
  const Difference d = AgainstTwin("meshes.mdl", def);
  EXPECT_GT(d.peak, 0.01);
  EXPECT_LE(d.worst, 1e-9 * d.peak) << "peak " << d.peak << " worst " << d.worst << " from sample "
                                    << d.first << " of channel " << d.channel;
}

// The comparison can fail: each model with one parameter changed by 1 % is off by far more.
TEST(MdlFaust, OneChangedParameterFails) {
  struct Change {
    const char* file;
    const char* from;
    const char* to;
  };
  for (const Change& c :
       {Change{"linear.mdl", "@K param 0.05", "@K param 0.0505"},
        Change{"linear.mdl", "@s3 spring @m3 @o 0.01", "@s3 spring @m3 @o 0.0101"},
        Change{"nonlinear.mdl", "@bw nlBow @c @d 0.005 0.01", "@bw nlBow @c @d 0.00505 0.01"},
        Change{"nonlinear.mdl", "@pl nlPluck @a @g 0.02 0.05", "@pl nlPluck @a @g 0.02 0.0505"},
        Change{"nonlinear.mdl", "@q nlSpring2 @b @c 0.01 0.5", "@q nlSpring2 @b @c 0.01 0.505"},
        Change{"nonlinear.mdl", "@cu nlSpring3 @d @e 0.004 2 ", "@cu nlSpring3 @d @e 0.004 2.02 "},
        Change{"linear.mdl", "@w massG 0.5 0. 0. 0.001", "@w massG 0.5 0. 0. 0.00101"},
        Change{"contact.mdl", "0.05 0.05 -0.1", "0.05 0.05 -0.101"},
        Change{"clipped.mdl", "0.001 1 0.02 0.0001", "0.001 1 0.0202 0.0001"},
        Change{"clipped.mdl", "0.001 1 0.02", "0.001 1.01 0.02"},
        Change{"clipped.mdl", "0.05 0.0005 -0.3", "0.05 0.0005 -0.303"},
        Change{"clipped.mdl", "0.005 1 0.05", "0.005 1.01 0.05"},
        Change{"clipped.mdl", "@c @d 0.01 0.5 1", "@c @d 0.01 0.505 1"},
        Change{"strings.mdl", "stiffString 5 1 0.05 0.01", "stiffString 5 1 0.05 0.0101"},
        Change{"strings.mdl", "0.08 0.0002 0.001", "0.08 0.0002 0.00101"},
        Change{"strings.mdl", "string 4 1 0.1 ", "string 4 1 0.101 "},
        Change{"strings.mdl", "[@t 0.6]", "[@t 0.606]"},
        Change{"strings.mdl", "[@s 0.8]", "[@s 0.808]"},
        Change{"meshes.mdl", "closedMesh 4 3 1 0.04", "closedMesh 4 3 1 0.0404"},
        Change{"meshes.mdl", "cornerMesh 3 3 1 0.06", "cornerMesh 3 3 1 0.0606"},
        Change{"meshes.mdl", "mesh 3 3 1 0.05", "mesh 3 3 1 0.0505"},
        Change{"meshes.mdl", "[@k 0.25 0.75]", "[@k 0.25 0.7575]"},
        Change{"meshes.mdl", "0.01 0.02 0.0002", "0.01 0.0202 0.0002"}}) {
    std::string text = ReadText(kData + "/" + c.file);
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, std::string(c.from).size(), c.to);
    const SceneDef def = SceneFromMdlText(text, c.file, 48000);
    const Difference d = AgainstTwin(c.file, def);
    EXPECT_GT(d.worst, 1e-6 * d.peak) << c.to;
  }
}

// The player's path (render): the default note at 0.05 s, velocity 100, into the frcInputs,
// heard by the mics on their own channels, against the Faust twin given the same impulse at
// sample 2400. The WAV's samples are floats: agreement to float rounding.
TEST(MdlFaust, RenderPlaysTheDefaultNoteLikeMiLib) {
  auto scene = std::make_shared<Scene>(SceneFromMdlFile(kData + "/linear.mdl", 48000));
  render::OfflineRenderOptions ro;
  ro.seconds = 0.5;
  ro.sampleRate = 48000;
  ro.midi = render::DefaultNote(scene->Def());
  ASSERT_EQ(ro.midi.size(), 2u);
  const render::OfflineRenderResult r = render::RenderOffline(scene, ro);
  ASSERT_EQ(r.channels, 3);
  const int samples = static_cast<int>(r.interleaved.size() / 3);
  Faust_linear faust;
  const int at = static_cast<int>(kMdlDefaultNoteSeconds * 48000);
  const Channels ref = RunFaust(faust, samples, at, kMdlImpulse * kMdlDefaultNoteVelocity / 127.0);
  Channels ours(3, std::vector<double>(samples));
  for (int n = 0; n < samples; ++n)
    for (int c = 0; c < 3; ++c) ours[c][n] = r.interleaved[static_cast<size_t>(n) * 3 + c];
  const Difference d = Compare(ours, ref);
  EXPECT_GT(d.peak, 0.01);
  EXPECT_LE(d.worst, 1e-6 * d.peak) << "peak " << d.peak;  // float's 2^-24, with margin
}

// Export, then load: the same samples, bit for bit, for each of our .mdl models (they are
// written back as the same modules, at the same places; a massG's origin comes back as one
// more, unlinked, ground).
TEST(MdlExport, RoundTripGivesTheSameSamples) {
  for (const char* file : {"linear.mdl", "contact.mdl", "nonlinear.mdl", "clipped.mdl"}) {
    const SceneDef def = SceneFromMdlFile(kData + "/" + file, 48000);
    const std::string text = MdlText(def);
    const SceneDef back = SceneFromMdlText(text, "back.mdl", 48000);
    const Channels a = RunOurs(def, 4800, 100), b = RunOurs(back, 4800, 100);
    ASSERT_EQ(a.size(), b.size()) << file << "\n" << text;
    for (size_t c = 0; c < a.size(); ++c) EXPECT_EQ(a[c], b[c]) << file << " out" << c + 1;
    // and a changed model does not: the test can fail
    std::string mobile;
    for (const MassDef& m : def.masses)
      if (m.mobile && mobile.empty()) mobile = m.name;
    const SceneDef other = SceneFromMdlText(
        text + "@extra mass 1 0 0\n@xs spring @extra @" + mobile + " 0.01\n", "other.mdl", 48000);
    const Channels o = RunOurs(other, 4800, 100);
    bool differs = false;
    for (size_t c = 0; c < a.size(); ++c) differs |= a[c] != o[c];
    EXPECT_TRUE(differs) << file;
  }
}

// A 1-D scene of ours (plain links at their rest length, the msd form) exported: the masses'
// displacements are the same to rounding, the plain |d| - L0 being the .mdl's signed d.
TEST(MdlExport, PlainStringExportsAsSpringDampers) {
  const SceneDef def = LoadSceneText(
      "[model]\ndims = 1\ntick_rate = \"audio\"\n"
      "[[mass]]\nname = \"g0\"\nmobile = false\nposition = [0]\n"
      "[[mass]]\nname = \"a\"\nposition = [1]\n[[mass]]\nname = \"b\"\nposition = [2]\n"
      "[[mass]]\nname = \"g1\"\nmobile = false\nposition = [3]\n"
      "[[link]]\nmass1 = \"g0\"\nmass2 = \"a\"\nstiffness = 0.1\ndamping = 0.001\n"
      "[[link]]\nmass1 = \"a\"\nmass2 = \"b\"\nstiffness = 0.1\ndamping = 0.001\n"
      "[[link]]\nmass1 = \"b\"\nmass2 = \"g1\"\nstiffness = 0.1\n"
      "[[listen]]\nmass = \"b\"\n[[note]]\nmass = \"a\"\nforce = 0.1\n",
      "string.toml", 48000);
  const std::string text = MdlText(def);
  EXPECT_NE(text.find("@a mass 1 0. 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("springDamper @g0 @a 0.10000000000000001 0.001"), std::string::npos) << text;
  EXPECT_NE(text.find("@l2 spring @b @g1"), std::string::npos) << text;
  EXPECT_NE(text.find("@out1 posOutput @b"), std::string::npos) << text;
  EXPECT_NE(text.find("@in1 frcInput @a"), std::string::npos) << text;
  const SceneDef back = SceneFromMdlText(text, "string.mdl", 48000);
  Model<double> m1 = BuildSceneModel<double>(def, def.integrator, 1);
  Model<double> m2 = BuildSceneModel<double>(back, back.integrator, 1);
  double worst = 0, peak = 0;
  for (int n = 0; n < 4800; ++n) {
    if (n == 10) m1.AddForce(1, 0, 0.1), m2.AddForce(1, 0, 0.1);
    m1.Step();
    m2.Step();
    const double u = m1.Position(2, 0) - 2;
    peak = std::max(peak, std::abs(u));
    worst = std::max(worst, std::abs(u - m2.Position(2, 0)));
  }
  EXPECT_GT(peak, 1e-3);
  EXPECT_LE(worst, 1e-12 * peak);
}

TEST(MdlExport, RefusesWhatHasNoMdlForm) {
  auto refusal = [](const std::string& toml) {
    try {
      MdlText(LoadSceneText(toml, "s.toml", 48000));
    } catch (const ScriptError& e) {
      return std::string(e.what());
    }
    return std::string("(exported)");
  };
  EXPECT_EQ(refusal("[model]\ndims = 2\n"), "export: model: the scene is 2-D; a .mdl model is 1-D");
  const std::string two =
      "[model]\ndims = 1\n[[mass]]\nposition = [0]\n[[mass]]\nname = \"b\"\nposition = [1]\n";
  EXPECT_EQ(refusal(two + "[[link]]\nmass1 = 0\nmass2 = 1\nstiffness = 1\npower = 2\n"),
            "export: link 0 (l0): P is not 1");
  EXPECT_EQ(refusal(two + "[[link]]\nmass1 = 0\nmass2 = 1\nstiffness = 1\nmax_length = 3\n"),
            "export: link 0 (l0): Lmin or Lmax bounds its force");
  EXPECT_EQ(refusal(two + "[[link]]\nmass1 = 0\nmass2 = 1\nstiffness = 1\nrest_length = 0.5\n"),
            "export: link 0 (l0): its rest length is not its length at load");
  EXPECT_EQ(refusal(two + "[[listen]]\nmass = \"b\"\nwhat = \"speed\"\n"),
            "export: listen on mass 1 (b): a .mdl output is a position or a force");
}

}  // namespace
}  // namespace msd
