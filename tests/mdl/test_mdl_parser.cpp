// The .mdl parser (fileformats/mdl_file.h) and its scene (instruments/mdl_scene.h): what it
// reads, and every refusal as one line "FILE:LINE: MODULE: why" (docs/mdl.md).
#include <gtest/gtest.h>

#include <string>

#include "engine/msd_message.h"
#include "fileformats/mdl_file.h"
#include "instruments/mdl_scene.h"

namespace msd {
namespace {

std::string Refusal(const std::string& text) {
  try {
    mdl::ParseMdl(text, "t.mdl");
  } catch (const mdl::MdlError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MdlParser, ReadsModulesParamsAndExpressions) {
  const mdl::MdlModel m = mdl::ParseMdl(
      "# a comment\n@K param 0.5\n@Z param (K + 1) * 2 ^ 2 / 4 - -1  # 2.5\n"
      "@g ground 0.\n@m mass K*2 0. 0.1\n@o osc 1 K Z 0 0\n"
      "@s spring @g @m K\n@sd spring @m @o K Z\n@d damper @m @o Z\n"
      "@c contact @m @o 1 2 0.5\n@in frcInput @m\n@out posOutput @o\n@f frcOutput @m\n",
      "t.mdl");
  ASSERT_EQ(m.masses.size(), 3u);
  EXPECT_EQ(m.masses[1].label, "m");
  EXPECT_DOUBLE_EQ(m.masses[1].m, 1.0);
  EXPECT_DOUBLE_EQ(m.masses[1].x1, 0.1);
  EXPECT_EQ(m.masses[2].type, mdl::MassType::kOsc);
  EXPECT_DOUBLE_EQ(m.masses[2].z, 2.5);
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.links[0].type, mdl::LinkType::kSpring);
  EXPECT_EQ(m.links[1].type, mdl::LinkType::kSpringDamper);  // spring with a Z
  EXPECT_EQ(m.links[2].type, mdl::LinkType::kDamper);
  EXPECT_DOUBLE_EQ(m.links[2].z, 2.5);
  EXPECT_EQ(m.links[3].type, mdl::LinkType::kContact);
  EXPECT_DOUBLE_EQ(m.links[3].threshold, 0.5);
  EXPECT_EQ(m.links[3].mass1, 1);
  EXPECT_EQ(m.links[3].mass2, 2);
  ASSERT_EQ(m.outputs.size(), 2u);
  EXPECT_EQ(m.outputs[1].type, mdl::OutputType::kForce);
  ASSERT_EQ(m.forceInputs.size(), 1u);
  EXPECT_EQ(m.forceInputs[0].mass, 1);
}

TEST(MdlParser, RefusesWithFileLineModuleAndWhy) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"@m mass 1 0\n",
       "t.mdl:1: mass: takes M X0 X1 (3 arguments, or 3 more of motion data), got 2 arguments"},
      {"\n@m mass 0 0 0\n", "t.mdl:2: mass: M must be > 0, got 0"},
      {"@m mass K 0 0\n", "t.mdl:1: mass: 'K': no param named 'K' before this line"},
      {"@K param 1 +\n", "t.mdl:1: param: '1+': a value is missing"},
      {"@K param\n", "t.mdl:1: param: takes a value, got 0 arguments"},
      {"@K param (1\n", "t.mdl:1: param: '(1': a '(' is not closed"},
      {"@K param 1/0\n", "t.mdl:1: param: '1/0': the value is not finite"},
      {"@m mass 1 0 0\n@s spring @m @x 1\n", "t.mdl:2: spring: no mass-type module @x above"},
      {"@m mass 1 0 0\n@s spring @m @m 1\n@t spring @m @s 1\n",
       "t.mdl:3: spring: @s is not a mass-type module"},
      {"@m mass 1 0 0\n@m ground 0\n", "t.mdl:2: ground: the label @m is used twice"},
      {"@m foo 1\n", "t.mdl:1: foo: not a module type of the .mdl format"},
      {"m mass 1 0 0\n", "t.mdl:1: m: a module line starts with its @label"},
      {"@m massG 1 0 0\n", "t.mdl:1: massG: takes M X0 X1 G (4 arguments"},
      {"@m mass 1 0 0\n@n mass 1 0 0\n@p nlPluck @m @n 1 0\n",
       "t.mdl:3: nlPluck: the scale must be > 0"},
      {"@m mass 1 0 0\n@p nlSpring3 @m @m 1 1\n", "t.mdl:2: nlSpring3: takes @m1 @m2 K Q Z"},
      {"@s string 10 1 0.1 0.01 0\n", "t.mdl:1: string: macros are not expanded yet"},
      {"@a audioParam 1\n@m mass a 0 0\n",
       "t.mdl:2: mass: the audioParam 'a' may only be a link's stiffness or damping"},
      {"@a audioParam 1\n@m mass 1 0 0\n@s spring @m @m a*2\n",
       "t.mdl:3: spring: the audioParam 'a' may not be in an expression"},
      {"@a audioParam 1 0\n", "t.mdl:1: audioParam: a min needs a max"},
  };
  for (const Case& c : cases) {
    const std::string got = Refusal(c.text);
    EXPECT_EQ(got.rfind(c.expected, 0), 0u) << c.text << " -> " << got;
    EXPECT_EQ(got.find('\n'), std::string::npos) << got;  // one line
  }
}

TEST(MdlParser, RefusesOutputsPastTheLimit) {
  std::string text = "@m mass 1 0 0\n";
  for (int i = 0; i <= mdl::kMaxMdlOutputs; ++i)
    text += "@o" + std::to_string(i) + " posOutput @m\n";
  EXPECT_EQ(Refusal(text), "t.mdl:66: posOutput: more than 64 outputs");
}

TEST(MdlScene, LabelsNameMassesAndLinksOutputsAreChannels) {
  const SceneDef def = SceneFromMdlText(
      "@a audioParam 0.1 0 1\n@g ground 0\n@m mass 2 0 -0.5\n@o osc 1 0.1 0 0 0\n"
      "@s spring @g @m a 0.01\n@d damper @m @o a\n@in frcInput @m\n@in2 frcInput @o\n"
      "@out1 posOutput @m\n@out2 frcOutput @o\n",
      "s.mdl", 44100);
  EXPECT_EQ(def.dims, 1);
  EXPECT_TRUE(def.audioRate);
  EXPECT_EQ(def.tickRate, 44100);
  ASSERT_EQ(def.masses.size(), 4u);  // g, m, o, and o's origin (after the file's)
  EXPECT_EQ(def.masses[1].name, "m");
  EXPECT_FALSE(def.masses[0].mobile);
  ASSERT_EQ(def.masses[1].speed.size(), 1u);
  EXPECT_DOUBLE_EQ(def.masses[1].speed[0], 0.5);  // X0 - X1
  EXPECT_FALSE(def.masses[3].mobile);
  ASSERT_EQ(def.links.size(), 3u);  // o's own, then s, d
  EXPECT_EQ(def.links[0].name, "o");
  EXPECT_EQ(def.links[1].name, "s");
  EXPECT_EQ(def.links[1].kind, LinkKind::kSigned);
  EXPECT_EQ(def.links[1].restLength, 0.0);
  EXPECT_EQ(def.channels, 2);
  ASSERT_EQ(def.listens.size(), 2u);
  EXPECT_EQ(def.listens[0].channel, 0);
  EXPECT_EQ(def.listens[1].what, ListenWhat::kForce);
  ASSERT_EQ(def.notes.size(), 1u);
  EXPECT_EQ(def.notes[0].masses, (std::vector<int>{1, 2}));
  ASSERT_EQ(def.ccs.size(), 2u);  // CC 1: s's K and d's D
  EXPECT_EQ(def.ccs[0].cc, 1);
  EXPECT_EQ(def.ccs[0].param, CcParam::kStiffness);
  EXPECT_EQ(def.ccs[0].links, (std::vector<int>{1}));
  EXPECT_EQ(def.ccs[1].param, CcParam::kDamping);
  EXPECT_EQ(def.ccs[1].links, (std::vector<int>{2}));
  EXPECT_EQ(def.ccs[0].outMax, 1.0);
  EXPECT_EQ(def.defaultNoteSeconds, kMdlDefaultNoteSeconds);
}

// [model] mdl = "F.mdl": the model's masses and links follow the scene's own, by their labels.
TEST(MdlScene, ATomlSceneIncludesAModelAndNamesItsLabels) {
  const std::string mdl = std::string(MSD_MDL_DATA) + "/contact.mdl";
  const std::string head = "[model]\ndims = 1\ntick_rate = \"audio\"\nmdl = \"" + mdl + "\"\n";
  const SceneDef def =
      LoadSceneText(head +
                        "[[mass]]\nname = \"own\"\nposition = [0]\n"
                        "[[listen]]\nmass = \"b\"\n"
                        "[[cc]]\ncc = 3\nparam = \"K\"\nlinks = \"sd\"\nout = [0, 1]\n",
                    "scene.toml", 48000);
  ASSERT_EQ(def.masses.size(), 4u);  // own, then g, a, b
  EXPECT_EQ(def.masses[0].name, "own");
  EXPECT_EQ(def.masses[3].name, "b");
  ASSERT_EQ(def.listens.size(), 1u);
  EXPECT_EQ(def.listens[0].mass, 3);
  ASSERT_EQ(def.ccs.size(), 1u);
  ASSERT_EQ(def.ccs[0].links.size(), 1u);
  EXPECT_EQ(def.links[def.ccs[0].links[0]].name, "sd");
  EXPECT_EQ(def.links[def.ccs[0].links[0]].mass1, 2);  // a, after the scene's own mass
  try {
    LoadSceneText("[model]\ndims = 2\nmdl = \"" + mdl + "\"\n", "two.toml", 48000);
    ADD_FAILURE() << "a 2-D scene took a .mdl";
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()),
              "two.toml:3: model.mdl: a .mdl model is 1-D but the scene is 2-D");
  }
  try {
    LoadSceneText("[model]\ndims = 1\nmdl = \"" + std::string(MSD_MDL_DATA) + "/contact.dsp\"\n",
                  "bad.toml", 48000);
    ADD_FAILURE() << "a .dsp read as a .mdl";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.dsp:1: "), std::string::npos) << e.what();
  }
}

TEST(MdlScene, RefusalIsAScriptError) {
  EXPECT_THROW(SceneFromMdlText("@m mass\n", "s.mdl", 48000), ScriptError);
  EXPECT_THROW(SceneFromMdlFile("/nonexistent/x.mdl"), ScriptError);
}

}  // namespace
}  // namespace msd
