#include "host/terminal_command.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace msd::host {
namespace {

using K = TerminalCommand::Kind;

TEST(TerminalCommand, ParsesEachVerb) {
  TerminalCommand c = ParseTerminalCommand("cc 1 64");
  EXPECT_EQ(c.kind, K::kScene);
  ASSERT_NE(c.scene.As<SceneCommand::ControlChange>(), nullptr);
  EXPECT_EQ(c.scene.As<SceneCommand::ControlChange>()->cc, 1);
  EXPECT_EQ(c.scene.As<SceneCommand::ControlChange>()->value, 64.0f);
  c = ParseTerminalCommand("  tonic 62.5  # comment");
  ASSERT_NE(c.scene.As<SceneCommand::SetTonic>(), nullptr);
  EXPECT_EQ(c.scene.As<SceneCommand::SetTonic>()->note, 62.5f);
  c = ParseTerminalCommand("preset granular");
  EXPECT_EQ(c.kind, K::kPreset);
  EXPECT_EQ(c.preset, "granular");
  c = ParseTerminalCommand("note 60");
  EXPECT_EQ(c.kind, K::kNoteOn);
  EXPECT_EQ(c.velocity, 100);
  c = ParseTerminalCommand("grab 0.5 -1");
  ASSERT_NE(c.scene.As<SceneCommand::Grab>(), nullptr);
  EXPECT_EQ(c.scene.As<SceneCommand::Grab>()->point.at[1], -1.0f);
  c = ParseTerminalCommand("bang");
  EXPECT_EQ(c.kind, K::kScene);
  EXPECT_NE(c.scene.As<SceneCommand::Bang>(), nullptr);
  c = ParseTerminalCommand("reset");  // ordered with the edits
  EXPECT_EQ(c.kind, K::kEdit);
  EXPECT_EQ(c.edit, "reset");
  EXPECT_EQ(ParseTerminalCommand("quit").kind, K::kQuit);
  EXPECT_EQ(ParseTerminalCommand("").kind, K::kNone);
}

TEST(TerminalCommand, TickRateAndIntegrator) {
  TerminalCommand c = ParseTerminalCommand("tickrate 400");
  EXPECT_EQ(c.kind, K::kScene);
  ASSERT_NE(c.scene.As<SceneCommand::SetTickRate>(), nullptr);
  EXPECT_EQ(c.scene.As<SceneCommand::SetTickRate>()->hz, 400.0);
  c = ParseTerminalCommand("integrator rk4 2");
  ASSERT_NE(c.scene.As<SceneCommand::SetIntegrator>(), nullptr);
  EXPECT_EQ(c.scene.As<SceneCommand::SetIntegrator>()->kind, IntegratorKind::kRk4);
  EXPECT_EQ(c.scene.As<SceneCommand::SetIntegrator>()->substeps, 2);
  c = ParseTerminalCommand("integrator msd");
  EXPECT_EQ(c.scene.As<SceneCommand::SetIntegrator>()->kind, IntegratorKind::kMsd);
  EXPECT_EQ(c.scene.As<SceneCommand::SetIntegrator>()->substeps, 1);
  for (const char* bad : {"tickrate", "tickrate 0", "tickrate fast", "integrator euler",
                          "integrator rk4 0", "integrator rk4 100", "integrator"})
    EXPECT_THROW(ParseTerminalCommand(bad), std::invalid_argument) << bad;
}

TEST(TerminalCommand, EditCarriesTheMsdMessage) {
  const TerminalCommand c = ParseTerminalCommand("  edit setLMax   chain 2 ");
  EXPECT_EQ(c.kind, TerminalCommand::Kind::kEdit);
  EXPECT_EQ(c.edit, "setLMax chain 2");
  EXPECT_THROW(ParseTerminalCommand("edit"), std::invalid_argument);
}

TEST(TerminalCommand, RefusesBadInputWithOneLine) {
  EXPECT_THROW(ParseTerminalCommand("cc 1 300"), std::invalid_argument);
  EXPECT_THROW(ParseTerminalCommand("cc 1"), std::invalid_argument);
  EXPECT_THROW(ParseTerminalCommand("tonic sixty"), std::invalid_argument);
  EXPECT_THROW(ParseTerminalCommand("tonic nan"), std::invalid_argument);
  EXPECT_THROW(ParseTerminalCommand("explode"), std::invalid_argument);
  try {
    ParseTerminalCommand("cc 1 300");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cc: 300 is not in 0..127");
  }
}

}  // namespace
}  // namespace msd::host
