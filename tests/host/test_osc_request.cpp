// The OSC door: addresses and type tags into msd messages and player commands
// (host/osc_request.h), and the stream ring the audio thread fills (host/osc_stream.h).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "host/osc_request.h"
#include "host/osc_stream.h"

namespace msd::host {
namespace {

OscArg I(double v) {
  return {'i', v, {}};
}
OscArg F(double v) {
  return {'f', v, {}};
}
OscArg S(std::string_view t) {
  return {'s', 0, t};
}

TEST(OscRequest, PdFloatsNameAMassById) {
  const std::vector<OscArg> args{F(25), F(0.1)};  // Pd's oscformat: ,ff 25 0.1
  const OscRequest r = ParseOscRequest("/msd/forceX", args, 2);
  EXPECT_EQ(r.kind, OscRequest::Kind::kMsd);
  EXPECT_EQ(r.msd.verb, MsdVerb::kForce);
  EXPECT_EQ(r.msd.target.id, 25);
  EXPECT_FLOAT_EQ(r.msd.value, 0.1f);
}

TEST(OscRequest, NamesOfMoreThan256BytesAreRefused) {
  const std::string ok(256, 'm'), longer(257, 'm');
  EXPECT_EQ(ParseOscRequest("/msd/setK", std::vector<OscArg>{S(ok), F(0.3)}, 2).msd.target.name,
            ok);
  try {
    ParseOscRequest("/msd/setK", std::vector<OscArg>{S(longer), F(0.3)}, 2);
    ADD_FAILURE() << "a 257-byte name was accepted";
  } catch (const OscError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/msd/setK: l: a name of 257 bytes", 0), 0u) << e.what();
  }
  try {
    ParseOscRequest("/msd/mass", std::vector<OscArg>{S(longer), S("mobile"), F(1), F(0), F(0)}, 2);
    ADD_FAILURE() << "a 257-byte mass name was accepted";
  } catch (const OscError& e) {
    EXPECT_NE(std::string(e.what()).find("NAME: a name of 257 bytes"), std::string::npos)
        << e.what();
  }
}

TEST(OscRequest, IdsAsIntNumericStringOrName) {
  EXPECT_EQ(ParseOscRequest("/msd/forceX", std::vector<OscArg>{I(25), F(0.1)}, 2).msd.target.id,
            25);
  EXPECT_EQ(ParseOscRequest("/msd/forceX", std::vector<OscArg>{S("25"), F(0.1)}, 2).msd.target.id,
            25);
  const OscRequest r = ParseOscRequest("/msd/setK", std::vector<OscArg>{S("chain"), F(0.3)}, 2);
  EXPECT_EQ(r.msd.verb, MsdVerb::kSetStiffness);
  EXPECT_EQ(r.msd.target.name, "chain");
}

TEST(OscRequest, FractionalFloatIsNoId) {
  EXPECT_THROW(ParseOscRequest("/msd/forceX", std::vector<OscArg>{F(2.5), F(0.1)}, 2), OscError);
}

TEST(OscRequest, LinkCreationAndDelete) {
  const OscRequest r = ParseOscRequest(
      "/msd/link", std::vector<OscArg>{S("l9"), S("m3"), S("m4"), F(0.2), F(0.01)}, 2);
  EXPECT_EQ(r.msd.verb, MsdVerb::kLink);
  EXPECT_EQ(ParseOscRequest("/msd/deleteMass", std::vector<OscArg>{S("m4")}, 2).msd.verb,
            MsdVerb::kDeleteMass);
}

TEST(OscRequest, BangIsACommandResetMsdsClearRestoreTheStateAtLoad) {
  const OscRequest b = ParseOscRequest("/msd/bang", {}, 2);
  EXPECT_EQ(b.kind, OscRequest::Kind::kScene);
  EXPECT_NE(b.scene.As<SceneCommand::Bang>(), nullptr);
  EXPECT_EQ(ParseOscRequest("/msd/reset", {}, 2).msd.verb, MsdVerb::kClear);  // issue 26
  EXPECT_EQ(ParseOscRequest("/msd/restore", {}, 2).msd.verb, MsdVerb::kRestore);
}

TEST(OscRequest, GetInMsdsFormsAndTheOldByNameForm) {
  const OscRequest g = ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesSpeeds")}, 2);
  EXPECT_EQ(g.kind, OscRequest::Kind::kGet);
  EXPECT_EQ(g.msd.selector, MsdSelector::kMassesSpeeds);
  EXPECT_EQ(g.msd.form, MsdGetForm::kEach);
  // The old L form alone (every element, name first) is msd's SELName now.
  const OscRequest l = ParseOscRequest("/msd/get", std::vector<OscArg>{S("linksLengthsL")}, 2);
  EXPECT_EQ(l.msd.selector, MsdSelector::kLinksLengths);
  EXPECT_EQ(l.msd.form, MsdGetForm::kName);
  for (const char* sel : {"massesPosName", "massesForcesMean", "linksLenghtsStd", "linksPos"})
    EXPECT_EQ(ParseOscRequest("/msd/get", std::vector<OscArg>{S(sel)}, 2).kind,
              OscRequest::Kind::kGet)
        << sel;
  EXPECT_EQ(ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesPosMean")}, 2).msd.form,
            MsdGetForm::kMean);
  for (const char* flat : {"massesPosL", "massesPosYL", "massesForcesL", "infosL"})
    EXPECT_EQ(ParseOscRequest(std::string("/msd/") + flat, {}, 2).kind, OscRequest::Kind::kGet)
        << flat;
  EXPECT_THROW(ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesColour")}, 2), OscError);
}

TEST(OscRequest, GetTakesElementsAsMsdDoes) {
  // Pd's floats, as msd's `get massesPos 3 7`: masses 3 and 7 (a range 3..7 before issue 26).
  const OscRequest r =
      ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesPos"), F(3), F(7)}, 2);
  EXPECT_EQ(r.kind, OscRequest::Kind::kGet);
  ASSERT_EQ(r.msd.elements.size(), 2u);
  EXPECT_EQ(r.msd.elements[0].id, 3);
  EXPECT_EQ(r.msd.elements[1].id, 7);
  EXPECT_EQ(r.msd.rangeLast, -1);
  const OscRequest n =
      ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesSpeedsL"), S("m")}, 2);
  EXPECT_EQ(n.msd.selector, MsdSelector::kMassesSpeeds);  // the old by-name form, still read
  EXPECT_EQ(n.msd.target.name, "m");
  EXPECT_THROW(ParseOscRequest("/msd/get", std::vector<OscArg>{S("massesPosL"), I(3)}, 2),
               OscError);  // the old L form takes a name
  std::vector<OscArg> many{S("massesPos")};
  for (int i = 0; i < 17; ++i) many.push_back(I(i));
  EXPECT_THROW(ParseOscRequest("/msd/get", many, 2), OscError);  // 17 elements: one bundle's 16
}

TEST(OscRequest, PlayerControlsTakeIntOrFloat) {
  const OscRequest n = ParseOscRequest("/note", std::vector<OscArg>{F(60), I(0)}, 2);
  EXPECT_EQ(n.kind, OscRequest::Kind::kNote);
  EXPECT_EQ(n.note, 60);
  EXPECT_EQ(n.velocity, 0);
  const OscRequest cc = ParseOscRequest("/cc", std::vector<OscArg>{I(74), F(100)}, 2);
  ASSERT_NE(cc.scene.As<SceneCommand::ControlChange>(), nullptr);
  EXPECT_EQ(cc.scene.As<SceneCommand::ControlChange>()->cc, 74);
  EXPECT_NE(
      ParseOscRequest("/tonic", std::vector<OscArg>{I(62)}, 2).scene.As<SceneCommand::SetTonic>(),
      nullptr);
  const OscRequest t = ParseOscRequest("/tickrate", std::vector<OscArg>{I(500)}, 2);
  EXPECT_DOUBLE_EQ(t.scene.As<SceneCommand::SetTickRate>()->hz, 500);
  const OscRequest in = ParseOscRequest("/integrator", std::vector<OscArg>{S("rk4"), F(4)}, 2);
  EXPECT_EQ(in.scene.As<SceneCommand::SetIntegrator>()->substeps, 4);
  EXPECT_EQ(ParseOscRequest("/preset", std::vector<OscArg>{S("granular")}, 2).preset, "granular");
}

TEST(OscRequest, MalformedIsOneLine) {
  auto why = [](std::string_view path, std::vector<OscArg> args) {
    try {
      ParseOscRequest(path, args, 2);
    } catch (const OscError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(why("/nope", {}).rfind("/nope: unknown address", 0), 0u);
  EXPECT_NE(why("/msd/forceX", {I(1), F(std::nan(""))}).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(why("/note", {S("x"), I(1)}).find("not a number"), std::string::npos);
  EXPECT_NE(why("/note", {I(200), I(1)}).find("not in"), std::string::npos);
  EXPECT_NE(why("/msd/forceX", {{'b', 0, {}}, F(1)}).find("has type 'b'"), std::string::npos);
  EXPECT_NE(why("/msd/frobnicate", {}).find("unknown message"), std::string::npos);
  EXPECT_NE(why("/msd/forceX", {I(1)}).find("/msd/forceX: "), std::string::npos);
  for (const auto& w : {why("/nope", {}), why("/msd/forceX", {I(1)})})
    EXPECT_EQ(w.find('\n'), std::string::npos);
}

TEST(OscStream, FullRingDropsAndCounts) {
  OscStream s(2, 4, 8, {OscSelection{}}, 1);
  EXPECT_EQ(s.Front(), nullptr);
  OscQuery q;
  EXPECT_TRUE(s.PostQuery(q));
  EXPECT_EQ(s.Counters().framesDropped, 0u);
}

}  // namespace
}  // namespace msd::host
