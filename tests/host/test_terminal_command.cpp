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
  EXPECT_EQ(c.edit, "restore");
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

// issue 30: `help` and `help CMD` give each command's arguments; every command that parses
// carries its one-line answer; the banner lists what the scene binds.
TEST(TerminalCommand, HelpGivesEveryCommandsArguments) {
  const TerminalCommand all = ParseTerminalCommand("help");
  EXPECT_EQ(all.kind, TerminalCommand::Kind::kHelp);
  for (const char* usage :
       {"cc NUMBER VALUE", "tonic NOTE", "tickrate HZ", "integrator NAME", "note NOTE [VELOCITY]",
        "off NOTE", "grab X [Y [Z]]", "move X", "release", "bang", "reset", "edit MESSAGE",
        "preset NAME|FILE", "status", "quit"})
    EXPECT_NE(all.text.find(usage), std::string::npos) << usage << " in\n" << all.text;
  EXPECT_EQ(ParseTerminalCommand("help cc").text,
            "cc NUMBER VALUE: a MIDI control change to the scene (0..127 each)");
  EXPECT_THROW(ParseTerminalCommand("help explode"), std::invalid_argument);
}

TEST(TerminalCommand, EveryCommandCarriesAOneLineAnswer) {
  for (const char* line :
       {"cc 1 64", "tonic 62", "tickrate 400", "integrator rk4 2", "note 60", "off 60", "grab 1 2",
        "move 1 2", "release", "bang", "reset", "edit forceX 25 0.1", "preset granular", "quit"}) {
    const TerminalCommand c = ParseTerminalCommand(line);
    EXPECT_EQ(c.text.rfind(std::string("ok: ") + line, 0), 0u) << line << ": " << c.text;
    EXPECT_EQ(c.text.find('\n'), std::string::npos) << c.text;
  }
}

TEST(TerminalCommand, TheBannerListsTheScenesKeysAndCcs) {
  SceneDef def;
  def.name = "demo";
  NoteBinding b;
  b.type = ExciterKind::kStrike;
  b.low = 36;
  b.high = 96;
  b.masses = {19};
  b.axis = 2;
  def.notes.push_back(b);
  CcBinding cc;
  cc.cc = 1;
  cc.links = {0, 1};
  cc.outMin = 0.01;
  cc.outMax = 0.2;
  def.ccs.push_back(cc);
  const std::string banner = SceneBanner(def);
  EXPECT_NE(banner.find("keys 36-96: strike mass 19 along z"), std::string::npos) << banner;
  EXPECT_NE(banner.find("CC 1: K of links 0,1, 0.01 .. 0.2"), std::string::npos) << banner;
  EXPECT_NE(banner.find("help"), std::string::npos) << banner;
}

}  // namespace
}  // namespace msd::host
