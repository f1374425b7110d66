// Hostile scene files (issue 11): sizes the file asks for are bounded before anything is
// allocated, and what was accepted silently is refused with FILE:LINE: FIELD.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "engine/msd_program.h"
#include "instruments/scene.h"
#include "instruments/scene_player.h"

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

TEST(HostileScene, NameLinkedProductIsBounded) {
  // 2,100 masses named "n" linked to themselves by name: 4.4e6 links, over the limit.
  const std::string e = LoadError(
      "[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\nname = \"n\"\ncount = 2100\n"
      "[[link]]\nmass1 = \"n\"\nmass2 = \"n\"\n");
  EXPECT_NE(e.find("mass1: makes 4410000 links; at most 4194304"), std::string::npos) << e;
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
