// Hostile scene files (issue 11): sizes the file asks for are bounded before anything is
// allocated, and what was accepted silently is refused with FILE:LINE: FIELD.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "engine/msd_program.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

std::string LoadError(const std::string& text) {
  try {
    LoadSceneText(text, "hostile.toml");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

const char* kTwoMasses = R"(
[model]
dims = 2
[[mass]]
name = "a"
position = [0, 0]
[[mass]]
name = "b"
position = [1, 0]
)";

TEST(HostileScene, EmptyMassListIsRefused) {
  const std::string e =
      LoadError(std::string(kTwoMasses) + "[[link]]\nmass1 = \"a\"\nmass2 = []\n");
  EXPECT_NE(e.find("hostile.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("mass2: names no mass"), std::string::npos) << e;
}

TEST(HostileScene, PlainLinkWithDampingListIsRefused) {
  const std::string e = LoadError(std::string(kTwoMasses) +
                                  "[[link]]\nmass1 = \"a\"\nmass2 = \"b\"\ndamping = [1, 2]\n");
  EXPECT_NE(e.find("damping: a list of values needs per_axis = true"), std::string::npos) << e;
}

TEST(HostileScene, GridProductIsBoundedBeforeAllocating) {
  const std::string e =
      LoadError("[model]\ndims = 2\n[[generate]]\ntype = \"grid\"\nrows = 100000\ncols = 100000\n");
  EXPECT_NE(e.find("rows: makes 10000000000 masses; at most 4194304"), std::string::npos) << e;
}

TEST(HostileScene, SceneMemoryIsBounded) {
  // 4e6 masses is within the count limit but not within 1 GiB at 32 dimensions.
  const std::string e =
      LoadError("[model]\ndims = 32\n[[generate]]\ntype = \"chain\"\ncount = 4000000\n");
  EXPECT_NE(e.find("count: needs more than 1 GiB"), std::string::npos) << e;
}

TEST(HostileScene, AGeneratedChainCountsTheLinksItMakes) {
  // A chain makes count - 1 links (a grid rows(cols - 1) + (rows - 1)cols): counted as 2 a
  // mass, a chain of 2.1 to 4.2 million masses was refused for links it would not make.
  const std::string e = LoadError(
      "[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\ncount = 3300000\n"
      "link = { stiffness = 0.1 }\n");
  EXPECT_NE(e.find("count: needs more than 1 GiB for 3300000 masses and 3299999 links in 1-D"),
            std::string::npos)
      << e;
  const std::string grid = LoadError(
      "[model]\ndims = 2\n[[generate]]\ntype = \"grid\"\nrows = 2000\ncols = 1500\n"
      "link = { stiffness = 0.1 }\n");
  EXPECT_NE(grid.find("rows: makes 5996500 links; at most 4194304"), std::string::npos) << grid;
}

TEST(HostileScene, NameLinkedProductIsBounded) {
  // 2,100 masses named "n" linked to themselves by name: 4.4e6 links, over the limit.
  const std::string e = LoadError(
      "[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\nname = \"n\"\ncount = 2100\n"
      "[[link]]\nmass1 = \"n\"\nmass2 = \"n\"\n");
  EXPECT_NE(e.find("mass1: makes 4410000 links; at most 4194304"), std::string::npos) << e;
}

// `count` masses named "n" (a chain generator), then `links` [[link]] tables n-n.
std::string NameLinked(int count, int links) {
  std::string t = "[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\nname = \"n\"\ncount = " +
                  std::to_string(count) + "\n";
  for (int i = 0; i < links; ++i) t += "[[link]]\nmass1 = \"n\"\nmass2 = \"n\"\n";
  return t;
}

TEST(HostileScene, LinksMadeThroughNamesAreBoundedInAll) {
  // 1,050 masses of one name linked by name: 1.1 M links took 3.4 s to load and build.
  std::string e = LoadError(NameLinked(1050, 1));
  EXPECT_NE(
      e.find("hostile.toml:8: link[0].mass1: names 1050 x 1050 masses: the links made through "
             "names add up to 1102500; at most 65536"),
      std::string::npos)
      << e;
  // Each table within the bound, their sum over it: refused at the table that passes it.
  e = LoadError(NameLinked(200, 2));
  EXPECT_NE(e.find("hostile.toml:11: link[1].mass1: names 200 x 200 masses: the links made through "
                   "names add up to 80000; at most 65536"),
            std::string::npos)
      << e;
  // Within the bound: a full mesh of 200 masses (every ordered pair but a mass with itself).
  const SceneDef def = LoadSceneText(NameLinked(200, 1), "mesh.toml");
  EXPECT_EQ(def.links.size(), 200u * 199u);
}

TEST(HostileScript, OneLinkMessageAndAllOfThemAreBounded) {
  std::string masses = "dims 1\n";
  for (int i = 0; i < 300; ++i) masses += "mass n mobile 1 " + std::to_string(i) + "\n";
  try {
    ParseMsdScript(masses + "link l n n 0.1 0\n", "names.msd");
    ADD_FAILURE() << "300 x 300 links by name were accepted";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("names.msd:302: m1: names 300 x 300 masses: 90000 "
                                         "links; one link message makes at most 65536"),
              std::string::npos)
        << e.what();
  }
  // 200 x 200 is within one message's bound; two such messages are not, in all.
  std::string two = "dims 1\n";
  for (int i = 0; i < 200; ++i) two += "mass n mobile 1 " + std::to_string(i) + "\n";
  EXPECT_NO_THROW(ParseMsdScript(two + "link l n n 0.1 0\n", "one.msd"));
  try {
    ParseMsdScript(two + "link l n n 0.1 0\nlink k n n 0.1 0\n", "two.msd");
    ADD_FAILURE() << "2 x 39,800 links by name were accepted";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("two.msd:203: m1: the links made through names add up "
                                         "to 79600; at most 65536 in one script"),
              std::string::npos)
        << e.what();
  }
}

TEST(HostileScene, NamesOfMoreThan256BytesAreRefused) {
  const std::string ok(256, 'x'), longer(257, 'x');
  // A scene's mass, link and generator names.
  EXPECT_EQ(LoadError("[model]\ndims = 1\n[[mass]]\nname = \"" + ok + "\"\n"), "");
  std::string e = LoadError("[model]\ndims = 1\n[[mass]]\nname = \"" + longer + "\"\n");
  EXPECT_NE(e.find("hostile.toml:4: mass[0].name: a name of 257 bytes ('xxxx"), std::string::npos)
      << e;
  EXPECT_NE(e.find("'); at most 256"), std::string::npos) << e;
  EXPECT_LT(e.size(), 200u) << e;  // the name is echoed cut, not whole
  e = LoadError(std::string(kTwoMasses) + "[[link]]\nname = \"" + longer +
                "\"\nmass1 = \"a\"\nmass2 = \"b\"\n");
  EXPECT_NE(e.find("link[0].name: a name of 257 bytes"), std::string::npos) << e;
  e = LoadError("[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\nname = \"" + longer + "\"\n");
  EXPECT_NE(e.find("generate[0].name: a name of 257 bytes"), std::string::npos) << e;
  e = LoadError(std::string(kTwoMasses) + "[[link]]\nmass1 = \"" + longer + "\"\nmass2 = \"b\"\n");
  EXPECT_NE(e.find("link[0].mass1: a name of 257 bytes"), std::string::npos) << e;
  // A script's creations and references (the same parser reads edits and OSC's /msd/...).
  EXPECT_NO_THROW(ParseMsdScript("dims 1\nmass " + ok + " mobile 1 0\n", "ok.msd"));
  for (const std::string& line :
       {"mass " + longer + " mobile 1 0\n",
        "mass a mobile 1 0\nmass b mobile 1 1\nlink " + longer + " a b 1 0\n",
        "mass a mobile 1 0\nforceX " + longer + " 1\n"}) {
    try {
      ParseMsdScript("dims 1\n" + line, "long.msd");
      ADD_FAILURE() << "accepted a 257-byte name";
    } catch (const ScriptError& err) {
      EXPECT_NE(std::string(err.what()).find("a name of 257 bytes"), std::string::npos)
          << err.what();
      EXPECT_EQ(std::string(err.what()).rfind("long.msd:", 0), 0u) << err.what();
    }
  }
}

TEST(HostileScene, HugeDirectionIsNormalisedNotZeroed) {
  const SceneDef def = LoadSceneText(std::string(kTwoMasses) +
                                         "[[link]]\nmass1 = \"a\"\nmass2 = \"b\"\nkind = "
                                         "\"tangential\"\ndirection = [1e200, 1e200]\n",
                                     "big.toml");
  Model<double> m(2);
  for (const MassDef& d : def.masses) m.AddMass(d);
  for (const LinkDef& l : def.links) m.AddLink(l);
  ASSERT_EQ(m.LinkCount(), 1);
  EXPECT_NEAR(m.Direction(0)[0], std::sqrt(0.5), 1e-12);  // was 0: the norm overflowed
  EXPECT_NEAR(m.Direction(0)[1], std::sqrt(0.5), 1e-12);
  EXPECT_TRUE(IsUsableDirection(std::array<double, 2>{1e200, 1e200}.data(), 2));
}

// `render --video` of a 100-mass script drew 32 masses: the snapshot's room came from the
// scene file's own masses, and a script's are not among them.
TEST(HostileScene, SnapshotOfAScriptHoldsEveryMass) {
  SceneDef def;
  std::string text = "dims 1\n";
  for (int i = 0; i < 100; ++i)
    text += "mass m" + std::to_string(i) + " mobile 1 " + std::to_string(i) + "\n";
  def.file = "hundred.msd";
  def.script = ParseMsdScript(text, def.file);
  def.dims = 1;
  ScenePlayer player(std::make_shared<const Scene>(std::move(def)), 48000, 64);
  EXPECT_EQ(player.MakeSnapshot().massCount, 100);
}

}  // namespace
}  // namespace msd
