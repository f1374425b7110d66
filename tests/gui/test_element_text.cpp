// What the editor says about elements (issue 30): creation numbers and names on hover and for
// the selection, a link group's count after deletions and its real rest length.
#include <gtest/gtest.h>

#include <memory>

#include "app/gui/element_text.h"
#include "app/gui/window.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"

namespace msd::gui {
namespace {

// A chain of 4 masses 0.5 apart on x, its 3 links named "chain" with no rest_length given.
constexpr const char* kChain = R"([model]
dims = 2
[[generate]]
type = "chain"
name = "m"
count = 4
step = [0.5, 0]
link = { name = "chain", stiffness = 0.01 }
)";

Model<double> ChainModel() {
  const SceneDef def = LoadSceneText(kChain, "chain.toml");
  return BuildSceneModel<double>(def, def.integrator, def.substeps);
}

TEST(ElementText, MassesAndLinksByNumberAndName) {
  const Model<double> d = ChainModel();
  EXPECT_EQ(MassLabel(d, 2), "mass 2 'm'");
  EXPECT_EQ(LinkLabel(d, 1), "link 1 'chain': mass 1 - mass 2, L0 0.5");
  EXPECT_EQ(MassLabel(d, 40), "");
  EXPECT_EQ(SelectionText(d, {0, 3}, {2}), "masses 0 'm', 3 'm'; link 2 'chain'");
  EXPECT_EQ(SelectionText(d, {}, {}), "nothing selected");
}

TEST(ElementText, AGroupsCountFollowsDeletions) {
  Model<double> d = ChainModel();
  EXPECT_EQ(GroupLinkCount(d, "chain"), 3);
  d.DeleteLink(d.LinkIndexOfId(1));
  EXPECT_EQ(GroupLinkCount(d, "chain"), 2);
}

TEST(ElementText, ThePanelShowsTheGroupsRealRestLength) {
  auto scene = std::make_shared<Scene>(LoadSceneText(kChain, "chain.toml"));
  ScenePlayer player(scene, 48000, 256);
  const WindowScene w = DescribeScene(player, *scene, "chain");
  ASSERT_EQ(w.linkGroups.size(), 1u);
  EXPECT_TRUE(w.linkGroups[0].hasRestLength);
  EXPECT_DOUBLE_EQ(w.linkGroups[0].restLength, 0.5);  // the length at creation, not 0.2
}

}  // namespace
}  // namespace msd::gui
