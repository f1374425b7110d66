// The .mdl parser (fileformats/mdl_file.h) and its scene (instruments/scene/mdl_scene.h): what it
// reads, and every refusal as one line "FILE:LINE: MODULE: why" (docs/mdl.md).
#include <gtest/gtest.h>

#include <string>

#include "engine/msd_message.h"
#include "fileformats/mdl_file.h"
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"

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
      {"@m mass 1 0 0\n@s spring @m @x 1\n", "t.mdl:2: spring: no mass-type module @x in the file"},
      {"@m mass 1 0 0\n@s spring @m @m 1\n@t spring @m @s 1\n",
       "t.mdl:3: spring: @s is not a mass-type module"},
      {"@m mass 1 0 0\n@m ground 0\n", "t.mdl:2: ground: the label @m is used twice"},
      {"@m foo 1\n", "t.mdl:1: foo: not a module type of the .mdl format"},
      {"m mass 1 0 0\n", "t.mdl:1: m: a module line starts with its @label"},
      {"@m massG 1 0 0\n", "t.mdl:1: massG: takes M X0 X1 G (4 arguments"},
      {"@m mass 1 0 0\n@n mass 1 0 0\n@p nlPluck @m @n 1 0\n",
       "t.mdl:3: nlPluck: the scale must be > 0"},
      {"@m mass 1 0 0\n@p nlSpring3 @m @m 1 1\n", "t.mdl:2: nlSpring3: takes @m1 @m2 K Q Z"},
      {"@a audioParam 1 0\n", "t.mdl:1: audioParam: a min needs a max"},
      {"@a audioParam @out1\n", "t.mdl:1: audioParam: @out1 is not an input (@inN)"},
      // the macros and their points
      {"@s string 10 1 0.1\n", "t.mdl:1: string: takes N M K Z X0 (or N M K Z [Zo] X0 V), got 3"},
      {"@s string 1 1 0.1 0.01 0\n", "t.mdl:1: string: a string or chain needs 2 masses or more"},
      {"@s mesh 2.5 3 1 0.1 0.01 0\n",
       "t.mdl:1: mesh: a count of masses must be a whole number >= 1, got 2.5"},
      {"@s chain 4 0 0.1 0.01 0\n", "t.mdl:1: chain: M must be > 0, got 0"},
      {"@s_2 mass 1 0 0\n@s string 4 1 0.1 0.01 0\n",
       "t.mdl:2: string: the label @s_2 is used twice (line 1)"},
      {"@s string 4 1 0.1 0.01 0\n@s_r1 ground 0\n",
       "t.mdl:2: ground: the label @s_r1 is used twice (line 1)"},
      {"@s mesh 3 3 1 0.1 0.01 0\n@o posOutput [@s 0.5]\n",
       "t.mdl:2: posOutput: [@s 0.5]: a point of the mesh @s takes two places in [0, 1]"},
      {"@s string 4 1 0.1 0.01 0\n@o posOutput @s\n",
       "t.mdl:2: posOutput: @s: a point of the string @s takes one place in [0, 1]"},
      {"@m mass 1 0 0\n@o posOutput [@m 0.5]\n", "t.mdl:2: posOutput: [@m 0.5]: @m is not a macro"},
      {"@s string 4 1 0.1 0.01 0\n@o frcOutput [@s 0.5]\n",
       "t.mdl:2: frcOutput: [@s 0.5] falls between masses: a force output names one mass"},
      {"@s string 4 1 0.1 0.01 0\n@o posOutput [@s q]\n",
       "t.mdl:2: posOutput: 'q': no param named 'q' before this line"},
      {"@m mass 1 [0 0\n", "t.mdl:1: line: a '[' is not closed"},
      {"~begin\n", "t.mdl:1: ~begin: takes a buffer name (1 argument)"},
      // the clipped interactions
      {"@m mass 1 0 0\n@c nlContact @m @m 1 2 3\n",
       "t.mdl:2: nlContact: takes @m1 @m2 K Q Kup Z [threshold], got 3 arguments"},
      {"@m mass 1 0 0\n@c nlSpringDamper @m @m 0.01 -1 0.1 0\n",
       "t.mdl:2: nlSpringDamper: the cubic stiffness Q must be >= 0"},
      {"@m mass 1 0 0\n@b nlBow @m @m 0.1 0 1\n", "t.mdl:2: nlBow: the scale must be > 0"},

  };
  for (const Case& c : cases) {
    const std::string got = Refusal(c.text);
    EXPECT_EQ(got.rfind(c.expected, 0), 0u) << c.text << " -> " << got;
    EXPECT_EQ(got.find('\n'), std::string::npos) << got;  // one line
  }
}

// The macros as mi-gen~'s migen-integrated.genexpr computes them: masses label_i (i = i * W + j
// for a mesh), the ends, border or corners fixed, springs label_r<n> between neighbours, the
// stiff string's bending springs label_rs<n> over two masses, Zo dampers label_zo<n>.
TEST(MdlParser, MacrosExpandAsMiGenComputesThem) {
  const mdl::MdlModel m = mdl::ParseMdl(
      "@K param 0.1\n@s stiffString 5 1 K 0.01 0.001 0.\n@c chain 3 2 0.2 0 0.005 0.5 0\n"
      "@cm closedMesh 4 3 1 0.1 0.01 0.\n@k cornerMesh 3 3 1 0.1 0.01 0. 0.\n",
      "t.mdl");
  ASSERT_EQ(m.masses.size(), 5u + 3u + 1u + 12u + 9u);  // the chain's Zo has its fixed point
  EXPECT_EQ(m.masses[0].label, "s_0");
  EXPECT_TRUE(m.masses[0].fixed);
  EXPECT_FALSE(m.masses[1].fixed);
  EXPECT_TRUE(m.masses[4].fixed);
  EXPECT_EQ(m.masses[5].label, "c_0");
  EXPECT_FALSE(m.masses[5].fixed);  // a chain's ends move
  EXPECT_DOUBLE_EQ(m.masses[5].x0, 0.5);
  EXPECT_DOUBLE_EQ(m.masses[5].m, 2.0);
  int fixedCm = 0, fixedK = 0;
  for (int i = 0; i < 12; ++i) fixedCm += m.masses[9 + static_cast<size_t>(i)].fixed;
  for (int i = 0; i < 9; ++i) fixedK += m.masses[21 + static_cast<size_t>(i)].fixed;
  EXPECT_EQ(fixedCm, 10);  // a 4 x 3 closed mesh: 2 inside
  EXPECT_EQ(fixedK, 4);    // the corners
  EXPECT_EQ(m.masses[21 + 4].label, "k_4");
  // stiffString 5: r0..r3 between neighbours (K, Z), rs0..rs4: (0,1) (0,2) (1,3) (2,4) (3,4)
  ASSERT_GE(m.links.size(), 9u);
  EXPECT_EQ(m.links[0].label, "s_r0");
  EXPECT_DOUBLE_EQ(m.links[0].k, 0.1);
  EXPECT_DOUBLE_EQ(m.links[0].z, 0.001);
  const int bend[5][2] = {{0, 1}, {0, 2}, {1, 3}, {2, 4}, {3, 4}};
  for (int i = 0; i < 5; ++i) {
    const mdl::MdlLink& l = m.links[4 + static_cast<size_t>(i)];
    EXPECT_EQ(l.label, "s_rs" + std::to_string(i));
    EXPECT_EQ(l.mass1, bend[i][0]);
    EXPECT_EQ(l.mass2, bend[i][1]);
    EXPECT_DOUBLE_EQ(l.k, 0.01);
    EXPECT_DOUBLE_EQ(l.z, 0.0);
  }
  EXPECT_EQ(m.links[9].label, "c_r0");
  EXPECT_EQ(m.links[11].label, "c_zo0");
  EXPECT_EQ(m.links[11].type, mdl::LinkType::kDamper);
  EXPECT_DOUBLE_EQ(m.links[11].z, 0.005);
  // 4 x 3 mesh: 4 x 2 along j, 3 x 3 along i; 3 x 3: 12
  EXPECT_EQ(m.links.size(), 9u + 2u + 3u + 17u + 12u);
}

// A point of a macro between its masses: mi-gen~'s linear (string) and bilinear (mesh)
// weights; a link there goes to a proxy mass (proxy_<n>), a port shares among the masses.
TEST(MdlParser, PointsOfAMacroWeighTheirMasses) {
  const mdl::MdlModel m = mdl::ParseMdl(
      "@s string 5 1 0.1 0.01 0.\n@m mesh 3 3 1 0.1 0.01 0.\n@h mass 1 0 0\n"
      "@p nlPluck [@s 0.6] @h 0.1 0.01\n@q spring @h @s 0.2 0.5\n"
      "@o1 posOutput [@m 0.25 0.75]\n@o2 posOutput @m 1:0\n@in1 frcInput [@s 1]\n",
      "t.mdl");
  ASSERT_EQ(m.proxies.size(), 1u);  // [@s 0.6]: 2.4, between s_2 and s_3; @s 0.5 is s_2
  const mdl::MdlProxy& p = m.proxies[0];
  EXPECT_EQ(m.masses[static_cast<size_t>(p.mass)].label, "proxy_0");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[0].mass, 2);
  EXPECT_NEAR(p.points[0].weight, 0.6, 1e-12);
  EXPECT_EQ(p.points[1].mass, 3);
  EXPECT_NEAR(p.points[1].weight, 0.4, 1e-12);
  EXPECT_EQ(m.links.back().mass2, 2);         // MIMS's `@s 0.5` at the line's end: s_2 itself
  ASSERT_EQ(m.outputs[0].points.size(), 4u);  // (0.5, 1.5) among m_1, m_4, m_2, m_5
  EXPECT_EQ(m.outputs[0].points[0].mass, 5 + 1);
  EXPECT_DOUBLE_EQ(m.outputs[0].points[0].weight, 0.25);
  ASSERT_EQ(m.outputs[1].points.size(), 1u);  // (2, 0): m_6
  EXPECT_EQ(m.outputs[1].points[0].mass, 5 + 6);
  ASSERT_EQ(m.forceInputs[0].points.size(), 1u);  // the string's end
  EXPECT_EQ(m.forceInputs[0].points[0].mass, 4);
}

// mi-gen~'s forms: `[...]` expressions and [x y z] positions, mass M G X0 V, optional
// arguments (nlPluck's Z, nlBow's smooth, a macro's Zo and V), `@a audioParam @inN`, `~begin`.
TEST(MdlParser, ReadsMiGenForms) {
  const mdl::MdlModel m = mdl::ParseMdl(
      "~begin buf\n@s param 2\n@in2 posInput 0.\n@a audioParam @in3\n"
      "@m mass [1 + 1*s] [1 1 0.25] 0.\n@w mass 1 441 0. 4800\n@g ground [0 0 0]\n"
      "@p nlPluck @m @g 0.1 0.01 0.002\n@b nlBow @m @g 0.1 [0.002+0.004*s] s\n"
      "@c nlContact @m @g 0.01 0.1 0.2 0.01 -1\n@n nlSpringDamper @m @g 0.01 0.1 0.2 0.001\n"
      "@x spring @m @g a\n~end buf\n",
      "t.mdl");
  ASSERT_EQ(m.masses.size(), 4u);
  EXPECT_DOUBLE_EQ(m.masses[1].m, 3.0);
  EXPECT_DOUBLE_EQ(m.masses[1].x0, 0.25);
  EXPECT_EQ(m.masses[2].type, mdl::MassType::kMassG);
  EXPECT_DOUBLE_EQ(m.masses[2].gravity, 0.01);  // 441 / 44100
  EXPECT_DOUBLE_EQ(m.masses[2].speed, 4800);
  EXPECT_DOUBLE_EQ(m.links[0].z, 0.002);
  EXPECT_EQ(m.links[1].type, mdl::LinkType::kNlBowSmooth);
  EXPECT_DOUBLE_EQ(m.links[1].q, 0.01);
  EXPECT_EQ(m.links[2].type, mdl::LinkType::kNlContactClipped);
  EXPECT_DOUBLE_EQ(m.links[2].kUp, 0.2);
  EXPECT_DOUBLE_EQ(m.links[2].threshold, -1);
  EXPECT_EQ(m.links[3].type, mdl::LinkType::kNlSpringClipped);
  EXPECT_EQ(m.links[4].kParam, 0);  // the audioParam @in3: 0 at load, CC 1 over 0..1
  EXPECT_DOUBLE_EQ(m.audioParams[0].max, 1.0);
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
  EXPECT_TRUE(def.clock.Audio());
  EXPECT_EQ(def.clock.hz, 44100);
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

// A link to a point between a macro's masses meets a proxy (Model::AddProxy): placed at the
// weighted sum before the links, its force shared after; deleting one of its masses deletes
// it; a save that cannot hold it refuses in one line.
TEST(MdlScene, AProxyFollowsItsMassesAndSharesItsForce) {
  const SceneDef def = SceneFromMdlText(
      "@s chain 3 1 0.1 0 0\n@g ground 1\n@l spring [@s 0.25] @g 0.2\n", "p.mdl", 48000);
  ASSERT_EQ(def.proxies.size(), 1u);
  Model<double> model = BuildSceneModel<double>(def, def.integrator, 1);
  ASSERT_EQ(model.ProxyCount(), 1);
  const int proxy = model.MassIndexOfId(def.proxies[0].proxy);
  EXPECT_EQ(model.MassName(proxy), "proxy_0");
  model.Step();  // the spring to g at 1 pulls the point at 0.5 between s_0 and s_1
  const double f = 0.2 * (0 - 1);  // F = K (x_p - x_g) at the first tick, the point at 0
  EXPECT_NEAR(model.Position(0, 0), -0.5 * f, 1e-15);  // each mass -w F / M
  EXPECT_NEAR(model.Position(1, 0), -0.5 * f, 1e-15);
  EXPECT_EQ(model.Position(2, 0), 0.0);
  const double placed = 0.5 * model.Position(0, 0) + 0.5 * model.Position(1, 0);
  model.Step();  // placed before this tick's links, and held there by the mass stage
  EXPECT_EQ(model.Position(proxy, 0), placed);
  try {
    TomlSceneText("", model, "", "");
    ADD_FAILURE() << "a .toml held a proxy";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("points between a macro's masses"), std::string::npos);
  }
  model.DeleteMass(1);
  EXPECT_EQ(model.ProxyCount(), 0);
}

// A macro's masses and links, and a proxy, are named as docs/mdl.md says, for a scene's tables.
TEST(MdlScene, ATomlSceneNamesAMacrosElements) {
  const std::string mdl = std::string(MSD_MDL_DATA) + "/strings.mdl";
  const SceneDef def =
      LoadSceneText("[model]\ndims = 1\ntick_rate = \"audio\"\nmdl = \"" + mdl +
                        "\"\n[[listen]]\nmass = \"t_2\"\n[[listen]]\nmass = \"proxy_1\"\n"
                        "[[cc]]\ncc = 3\nparam = \"K\"\nlinks = \"t_rs1\"\nout = [0, 1]\n",
                    "scene.toml", 48000);
  ASSERT_EQ(def.listens.size(), 2u);
  EXPECT_EQ(def.masses[static_cast<size_t>(def.listens[0].mass)].name, "t_2");
  EXPECT_EQ(def.masses[static_cast<size_t>(def.listens[1].mass)].name, "proxy_1");
  ASSERT_EQ(def.ccs.size(), 1u);
  ASSERT_EQ(def.ccs[0].links.size(), 1u);
  const LinkDef& bend = def.links[static_cast<size_t>(def.ccs[0].links[0])];
  EXPECT_EQ(bend.name, "t_rs1");  // the stiff string's bending spring (t_0, t_2)
  EXPECT_EQ(def.masses[static_cast<size_t>(bend.mass2)].name, "t_2");
  EXPECT_EQ(def.proxies.size(), 2u);
}

TEST(MdlScene, RefusalIsAScriptError) {
  EXPECT_THROW(SceneFromMdlText("@m mass\n", "s.mdl", 48000), ScriptError);
  EXPECT_THROW(SceneFromMdlFile("/nonexistent/x.mdl"), ScriptError);
}

}  // namespace
}  // namespace msd
