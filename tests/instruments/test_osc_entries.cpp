// [osc] and [[osc]] in a scene (docs/osc.md): what the OSC stream sends, read at load; bad
// entries refused with FILE:LINE: FIELD.
#include <gtest/gtest.h>

#include <string>

#include "engine/msd_program.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

const char* kOscChain = R"(
[model]
dims = 2
[[generate]]
type = "chain"
name = "m"
count = 5
link = { name = "c", frequency_hz = 1.2, decay_s = 3.0 }
)";

std::string OscLoadError(const std::string& text) {
  try {
    LoadSceneText(text, "osc.toml");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(OscEntries, OneTableGivesEveryAndTheDefaultEntry) {
  const SceneDef d = LoadSceneText(std::string(kOscChain) + "[osc]\nevery = 4\n", "osc.toml");
  EXPECT_EQ(d.oscEvery, 4);
  EXPECT_TRUE(d.osc.empty());  // massesPos of every mass
}

TEST(OscEntries, EntriesSelectorsDescriptorsAndAddresses) {
  const SceneDef d = LoadSceneText(std::string(kOscChain) +
                                       "[[osc]]\nevery = 2\nwhat = \"massesSpeedsL\"\n"
                                       "mass = [1, 3]\n[[osc]]\nwhat = \"std_speed\"\n"
                                       "address = \"/chain/spread\"\n[[osc]]\nwhat = "
                                       "\"linksLengths\"\nlink = 2\n",
                                   "osc.toml");
  EXPECT_EQ(d.oscEvery, 2);
  ASSERT_EQ(d.osc.size(), 3u);
  EXPECT_EQ(d.osc[0].selector, MsdSelector::kMassesSpeeds);
  EXPECT_TRUE(d.osc[0].byName);
  EXPECT_EQ(d.osc[0].ids, (std::vector<int>{1, 3}));
  EXPECT_TRUE(d.osc[1].descriptor);
  EXPECT_EQ(d.osc[1].source, SourceKind::kStdSpeed);
  EXPECT_EQ(d.osc[1].address, "/chain/spread");
  EXPECT_EQ(d.osc[2].selector, MsdSelector::kLinksLengths);
  EXPECT_EQ(d.osc[2].ids, (std::vector<int>{2}));
  // msd's spelling and linksPos (issue 26), of links only.
  const SceneDef m = LoadSceneText(std::string(kOscChain) +
                                       "[[osc]]\nwhat = \"linksLenghts\"\n[[osc]]\n"
                                       "what = \"linksPos\"\nlink = [0, 1]\n",
                                   "osc.toml");
  ASSERT_EQ(m.osc.size(), 2u);
  EXPECT_EQ(m.osc[0].selector, MsdSelector::kLinksLengths);
  EXPECT_EQ(m.osc[1].selector, MsdSelector::kLinksPos);
  EXPECT_EQ(m.osc[1].ids, (std::vector<int>{0, 1}));
  EXPECT_NE(OscLoadError(std::string(kOscChain) + "[[osc]]\nwhat = \"linksPos\"\nmass = 1\n")
                .find("selects links"),
            std::string::npos);
}

TEST(OscEntries, BadEntriesAreRefusedWithTheirLine) {
  const std::string chain(kOscChain);
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nwhat = \"massesColour\"\n")
                .find("osc.toml:10: osc[0].what: 'massesColour' is not a get selector"),
            std::string::npos)
      << OscLoadError(chain + "[[osc]]\nwhat = \"massesColour\"\n");
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nwhat = \"mean_speed\"\nmass = 1\n")
                .find("mass: a descriptor is of the whole object"),
            std::string::npos);
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nwhat = \"massesPos\"\nmass = 99\n").find("mass: "),
            std::string::npos);
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nwhat = \"linksLengths\"\nlink = 9\n")
                .find("link: must be creation numbers of the scene's links (0 to 3)"),
            std::string::npos);
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nwhat = \"massesPos\"\naddress = \"no slash\"\n")
                .find("address: must be an OSC address"),
            std::string::npos);
  EXPECT_NE(OscLoadError(chain + "[[osc]]\nevery = 2\nwhat = \"massesPos\"\n[[osc]]\nevery = 3\n"
                                 "what = \"mean_position\"\n")
                .find("every: is 2 in an earlier [[osc]] entry"),
            std::string::npos);
  EXPECT_NE(OscLoadError(chain + "[osc]\nevery = 0\n").find("osc.every"), std::string::npos)
      << OscLoadError(chain + "[osc]\nevery = 0\n");
  EXPECT_NE(OscLoadError(chain + "[osc]\nevry = 2\n").find("unknown field"), std::string::npos);
}

}  // namespace
}  // namespace msd
