// Two messages of the msd vocabulary the editor needs (docs/design.md, "The msd message
// vocabulary"): `tabLink`, a table link (its spring force read from a file of `elongation
// force` pairs), which a script, `edit` and OSC can now create; and `undelete`, which makes a
// deleted mass or link again with its creation number at its place, so an undone deletion
// leaves the model exactly as it was. Also FormatMsdMessage, which writes a message back as
// text that parses to the same message.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "engine/msd_message_text.h"
#include "engine/msd_program.h"
#include "instruments/scene/msd_script.h"
#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

namespace fs = std::filesystem;

// `fn` throws E whose what() contains `part`.
template <typename E, typename F>
void ExpectThrowContains(F&& fn, const std::string& part) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected one with '" << part << "'";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

fs::path TempDir() {
  const fs::path d = fs::temp_directory_path() / ("msd-tablink-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A stiffening spring: force 0.05 e for |e| < 0.1, 0.5 e beyond (as a file of pairs).
fs::path WriteTable(const fs::path& dir, const std::string& name, double outer) {
  const fs::path p = dir / name;
  std::ofstream(p) << "# elongation force\n-1 " << -outer << "\n-0.1 -0.005\n0 0\n0.1 0.005\n1 "
                   << outer << "\n";
  return p;
}

// Every mass's position after each of `ticks` steps, exactly.
std::string Motion(Model<double> m, int ticks) {
  std::string out;
  char buf[64];
  for (int t = 0; t < ticks; ++t) {
    m.Step();
    for (int i = 0; i < m.MassCount(); ++i)
      for (int a = 0; a < m.Dims(); ++a) {
        std::snprintf(buf, sizeof buf, "%.17g ", m.Position(i, a));
        out += buf;
      }
    out += "\n";
  }
  return out;
}

// The structure with creation numbers, in order.
std::string Structure(const Model<double>& m) {
  std::string out;
  char buf[256];
  for (int i = 0; i < m.MassCount(); ++i) {
    std::snprintf(buf, sizeof buf, "m%d %s %.17g %d %.17g %.17g\n", m.MassId(i),
                  m.MassName(i).c_str(), m.Mass(i), m.IsMobile(i), m.Position(i, 0),
                  m.Position(i, 1));
    out += buf;
  }
  for (int l = 0; l < m.LinkCount(); ++l) {
    std::snprintf(buf, sizeof buf, "l%d %d %d-%d %.17g %.17g %.17g %.17g %p\n", m.LinkId(l),
                  static_cast<int>(m.Kind(l)), m.LinkMass1(l), m.LinkMass2(l), m.Stiffness(l),
                  m.Damping(l), m.RestLength(l), m.Power(l), static_cast<const void*>(m.Table(l)));
    out += buf;
  }
  return out;
}

TEST(TabLink, ParsesWithItsTableFileAndRefusesBadForms) {
  const MsdMessage m = ParseMsdText("tabLink t 0 1 0.2 0.01 springs.txt 1 0 3", 2);
  EXPECT_EQ(m.verb, MsdVerb::kLink);
  EXPECT_EQ(m.link.kind, LinkKind::kTable);
  EXPECT_EQ(m.table, "springs.txt");
  EXPECT_EQ(m.link.stiffness, 0.2);
  EXPECT_EQ(m.link.damping, 0.01);
  EXPECT_EQ(m.link.maxLength, 3.0);
  EXPECT_EQ(m.vectorSize, 0);
  // Over OSC the numbers come as numbers and the file as text.
  const MsdArg args[] = {{"t"},           {"", 0, true},    {"", 1, true},
                         {"", 0.2, true}, {"", 0.01, true}, {"springs.txt"}};
  EXPECT_EQ(ParseMsdMessage("tabLink", args, 2).table, "springs.txt");
  const MsdArg numberTable[] = {{"t"},           {"", 0, true},    {"", 1, true},
                                {"", 0.2, true}, {"", 0.01, true}, {"", 5, true}};
  ExpectThrowContains<ScriptError>([&] { ParseMsdMessage("tabLink", numberTable, 2); },
                                   "TABLE: '5' is not a file name");
  ExpectThrowContains<ScriptError>([&] { ParseMsdText("tabLink t 0 1 0.2 0.01", 2); },
                                   "NAME m1 m2 K D TABLE [Pow [Lmin [Lmax]]]");
  Model<double> model(2);
  RunMsdMessage(model, ParseMsdText("mass a mobile 1 0 0", 2));
  RunMsdMessage(model, ParseMsdText("mass b mobile 1 1 0", 2));
  ExpectThrowContains<ScriptError>(
      [&] { RunMsdMessage(model, ParseMsdText("tabLink t 0 1 0 0 /no/such/table.txt", 2)); },
      "TABLE: /no/such/table.txt: cannot open force table");
  EXPECT_EQ(model.LinkCount(), 0);
}

// A table link made by the message moves as the same link loaded with its table (LinkDef),
// and unlike one with another table.
TEST(TabLink, MovesAsTheTableLinkOfItsFile) {
  const fs::path dir = TempDir();
  const fs::path table = WriteTable(dir, "stiff.txt", 0.5);
  const fs::path other = WriteTable(dir, "soft.txt", 0.05);
  const auto build = [](const std::string& file, bool byMessage) {
    Model<double> m(2);
    RunMsdMessage(m, ParseMsdText("mass a fixed 1 0 0", 2));
    RunMsdMessage(m, ParseMsdText("mass b mobile 1 0.7 0.1", 2));
    if (byMessage) {
      RunMsdMessage(m, ParseMsdText("tabLink t 0 1 0 0.002 " + file + " 1 0 inf", 2));
      RunMsdMessage(m, ParseMsdText("setL 0 0.5", 2));
    } else {
      LinkDef def;
      def.mass1 = 0;
      def.mass2 = 1;
      def.kind = LinkKind::kTable;
      def.damping = 0.002;
      def.hasRestLength = true;
      def.restLength = 0.5;
      def.table = std::make_shared<const ForceTable>(ForceTable::Load(file));
      m.AddLink(def);
    }
    return m;
  };
  const Model<double> byMessage = build(table.string(), true);
  ASSERT_EQ(byMessage.Kind(0), LinkKind::kTable);
  ASSERT_NE(byMessage.Table(0), nullptr);
  EXPECT_EQ(byMessage.Table(0)->Source(), table.string());
  const std::string motion = Motion(byMessage, 400);
  EXPECT_EQ(motion, Motion(build(table.string(), false), 400));
  EXPECT_NE(motion, Motion(build(other.string(), true), 400));
  fs::remove_all(dir);
}

// The live path: resolved on one copy (which reads the file), applied on another that holds
// room for it (which adopts the table, no file read); both have the same link and table.
TEST(TabLink, ResolvedOnACopyAppliesOnTheLiveModel) {
  const fs::path dir = TempDir();
  const fs::path table = WriteTable(dir, "t.txt", 0.5);
  Model<double> live(2);
  RunMsdMessage(live, ParseMsdText("mass a fixed 1 0 0", 2));
  RunMsdMessage(live, ParseMsdText("mass b mobile 1 0.7 0", 2));
  Model<double>::Capacity room = live.Capacities();
  room.links = 8;
  room.sideRows = 8;
  room.names = 8;
  room.tables = 4;
  live.ReserveCapacity(room);
  Model<double> copy = live;
  MsdProgram program;
  ResolveMsdMessage(copy, ParseMsdText("tabLink t a b 0 0.01 " + table.string(), 2), program);
  ASSERT_EQ(program.tables.size(), 1u);
  GrowFor(copy, program.ops[0]);  // a copy has only the room it uses
  ASSERT_EQ(ApplyMsdOp(copy, program.ops[0], program, nullptr), MsdResult::kApplied);
  ASSERT_EQ(ApplyMsdOp(live, program.ops[0], program, nullptr), MsdResult::kApplied);
  EXPECT_EQ(live.TableCount(), 1u);
  EXPECT_EQ(Structure(live), Structure(copy));  // the same table object, too (%p)
  // A second link of the same file shares it: nothing new to adopt.
  MsdProgram second;
  ResolveMsdMessage(copy, ParseMsdText("tabLink u a b 0 0 " + table.string(), 2), second);
  EXPECT_TRUE(second.tables.empty());
  EXPECT_EQ(ApplyMsdOp(live, second.ops[0], second, nullptr), MsdResult::kApplied);
  EXPECT_EQ(live.TableCount(), 1u);
  // Deleting both links and resetting keeps the table in the model's list: never freed there.
  const std::weak_ptr<const ForceTable> weak = program.tables[0];
  program.Clear();
  copy = Model<double>(2);
  RunMsdMessage(live, ParseMsdText("deleteLink 1", 2));
  RunMsdMessage(live, ParseMsdText("deleteLink 0", 2));
  EXPECT_FALSE(weak.expired());
  fs::remove_all(dir);
}

TEST(TabLink, ScriptReadsItsTableBesideTheScript) {
  const fs::path dir = TempDir();
  WriteTable(dir, "beside.txt", 0.5);
  const fs::path script = dir / "s.msd";
  std::ofstream(script) << "dims 2\nmass a fixed 1 0 0\nmass b mobile 1 0.7 0\n"
                           "tabLink t a b 0 0.002 beside.txt\nat 10 tabLink u a b 0 0 beside.txt\n";
  const MsdScript s = LoadMsdScript(script.string());
  Model<double> m = BuildModel<double>(s);
  ASSERT_EQ(m.LinkCount(), 1);
  EXPECT_EQ(m.Table(0)->Source(), (dir / "beside.txt").lexically_normal().string());
  MsdSchedule schedule(s, m);
  MsdCounters counters;
  for (int t = 0; t <= 10; ++t) {
    schedule.RunBefore(m, t, counters, nullptr, [] {});
    m.Step();
  }
  EXPECT_EQ(m.LinkCount(), 2);
  EXPECT_EQ(m.Table(1), m.Table(0));  // one file, one table
  fs::remove_all(dir);
}

Model<double> Net() {
  Model<double> m(2);
  for (const char* msg :
       {"mass a fixed 1 0 0", "mass b mobile 1 0.5 0", "mass c mobile 2 0.5 0.5",
        "mass d mobile 1 0 0.5", "link s 0 1 0.05 0.001", "tLink t 1 2 0.04 0.002 0 1",
        "sLink u 2 3 0.03 0.2", "link v 3 0 0.02 0.001 1.5 0 2", "setL 0 0.55", "setD2 3 0.001"})
    RunMsdMessage(m, ParseMsdText(msg, 2));
  return m;
}

// A deleted mass and its links made again by `undelete`, in any order: the model is as it
// was, numbers, order and motion, bit for bit.
TEST(Undelete, MakesTheModelExactlyAsItWas) {
  const Model<double> before = Net();
  Model<double> m = Net();
  RunMsdMessage(m, ParseMsdText("deleteMass 1", 2));  // and links 0 and 1 with it
  ASSERT_EQ(m.MassCount(), 3);
  ASSERT_EQ(m.LinkCount(), 2);
  for (const char* msg :
       {"undelete 1 mass b mobile 1 0.5 0", "undelete 1 tLink t 1 2 0.04 0.002 0 1 1 0 inf",
        "undelete 0 link s 0 1 0.05 0.001", "setL 0 0.55"})
    RunMsdMessage(m, ParseMsdText(msg, 2));
  EXPECT_EQ(Structure(m), Structure(before));
  EXPECT_EQ(Motion(m, 300), Motion(before, 300));
  // The same messages as `mass` and `link` (what undo sent before) put them last: another
  // model, which the comparison tells apart.
  Model<double> appended = Net();
  for (const char* msg : {"deleteMass 1", "mass b mobile 1 0.5 0", "link s 0 4 0.05 0.001",
                          "tLink t 4 2 0.04 0.002 0 1", "setL 4 0.55"})
    RunMsdMessage(appended, ParseMsdText(msg, 2));
  EXPECT_NE(Structure(appended), Structure(before));
  EXPECT_NE(Motion(appended, 300), Motion(before, 300));
}

TEST(Undelete, RefusesANumberInUseOrNeverGiven) {
  Model<double> m = Net();
  ExpectThrowContains<ScriptError>(
      [&] { RunMsdMessage(m, ParseMsdText("undelete 2 mass x mobile 1 0 0", 2)); },
      "ID: the mass with creation number 2 exists");
  ExpectThrowContains<ScriptError>(
      [&] { RunMsdMessage(m, ParseMsdText("undelete 9 mass x mobile 1 0 0", 2)); },
      "ID: no mass was ever given creation number 9");
  ExpectThrowContains<ScriptError>([&] { ParseMsdText("undelete 1 setK 0 1", 2); },
                                   "undelete: makes a mass or a link again");
  ExpectThrowContains<ScriptError>([&] { ParseMsdText("undelete 1 link s a b 1 0", 2); },
                                   "m1: a link made again names its two masses by creation number");
  // Applied where the number is in use (a copy that went its own way): refused, not made.
  MsdProgram p;
  Model<double> gone = Net();
  RunMsdMessage(gone, ParseMsdText("deleteMass 3", 2));
  ResolveMsdMessage(gone, ParseMsdText("undelete 3 mass d mobile 1 0 0.5", 2), p);
  GrowFor(m, p.ops[0]);
  EXPECT_EQ(ApplyMsdOp(m, p.ops[0], p, nullptr), MsdResult::kRefused);
  EXPECT_EQ(m.MassCount(), 4);
}

// Every verb written back parses to the same message, which writes the same text again.
TEST(FormatMsdMessage, WritesTextThatParsesToTheSameMessage) {
  for (const char* text : {"mass a mobile 2 0.5 -1e-300",
                           "mass b fixed 1 1 2",
                           "link l 0 1 0.1 0.01 1.5 0 inf",
                           "tLink t a b 0.3 0.03 0 1 1 0 2",
                           "nLink n 0 1 0.4 0.04 1 -2 1 0.5 9",
                           "sLink s 0 1 0.1 2 1 0 inf",
                           "tabLink t 0 1 0 0.01 dir/f.txt 1 0 3",
                           "deleteMass 3",
                           "deleteLink chain",
                           "forceX 1 0.25",
                           "posY a -3",
                           "speedN 2 4 0.1",
                           "Xmin -inf",
                           "Ymax 2",
                           "setM 0 3",
                           "setK chain 0.1",
                           "setLMax 2 inf",
                           "setFixed 1",
                           "setMobile m",
                           "setLinkKind 0 tangential 1 0",
                           "setLinkKind 2 plain",
                           "grabMass 0.5 0.25 1",
                           "bang",
                           "reset",
                           "get massesPos",
                           "get linksLenghts 1 3",  // msd: links 1 and 3
                           "get massesSpeeds a",
                           "get massesPosMean",
                           "massesPosYL",
                           "infosL",
                           "setMassId 1 tip",
                           "undelete 4 mass a mobile 1 0 0",
                           "undelete 2 link l 0 1 0.1 0.01 1 0 inf"}) {
    const MsdMessage m = ParseMsdText(text, 2);
    const std::string written = FormatMsdMessage(m, 2);
    EXPECT_EQ(FormatMsdMessage(ParseMsdText(written, 2), 2), written) << text;
    if (std::string(text).find("speedN") == std::string::npos) {
      EXPECT_EQ(written, text);  // these are already in the written form
    }
  }
  EXPECT_EQ(FormatMsdMessage(ParseMsdText("speedN 2 4 0.1", 2), 2), "speedY 4 0.1");
  EXPECT_EQ(FormatMsdMessage(ParseMsdText("forceN 4 0 1", 4), 4), "forceN 4 0 1");
  EXPECT_EQ(MsdNumber(0.1), "0.1");
  EXPECT_EQ(MsdNumber(1.0 / 3), "0.3333333333333333");  // 16 digits read back
  EXPECT_EQ(std::strtod(MsdNumber(1.0 / 3).c_str(), nullptr), 1.0 / 3);
}

}  // namespace
}  // namespace msd::test
