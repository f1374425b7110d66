// Generated scenes are built in bulk (issue 11, the "hang" class of docs/reliability.md): the
// generators append in place, the loader's mirror is made only when a reference needs it, and
// the player copies its model fewer times. These tests hold the result to a model built mass
// by mass and link by link through the general API (Model::AddMass / AddLink) from the layout
// docs/scenes.md gives, bit for bit, creation order and structure version included (a scene's
// masses are made first, then its links, in the generators' order).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/split_mix64.h"

namespace msd {
namespace {

std::uint64_t Bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

// Every mass and link attribute, compared bit for bit, and the structure version (a hash of
// the sequence of structural changes: the same only if the elements were made in the same
// order with the same numbers).
void ExpectSameModel(const Model<double>& a, const Model<double>& b) {
  ASSERT_EQ(a.Dims(), b.Dims());
  ASSERT_EQ(a.MassCount(), b.MassCount());
  ASSERT_EQ(a.LinkCount(), b.LinkCount());
  EXPECT_EQ(a.StructureVersion(), b.StructureVersion());
  EXPECT_EQ(a.Directory().NameCount(), b.Directory().NameCount());
  for (int m = 0; m < a.MassCount(); ++m) {
    ASSERT_EQ(a.Masses().Id(m), b.Masses().Id(m)) << m;
    ASSERT_EQ(a.Directory().MassName(m), b.Directory().MassName(m)) << m;
    ASSERT_EQ(a.Directory().MassNameId(m), b.Directory().MassNameId(m)) << m;
    ASSERT_EQ(Bits(a.Masses().Mass(m)), Bits(b.Masses().Mass(m))) << m;
    ASSERT_EQ(a.Masses().IsMobile(m), b.Masses().IsMobile(m)) << m;
    for (int x = 0; x < a.Dims(); ++x) {
      ASSERT_EQ(Bits(a.Masses().Position(m, x)), Bits(b.Masses().Position(m, x)))
          << m << " axis " << x;
      ASSERT_EQ(Bits(a.Masses().PreviousPosition(m)[x]), Bits(b.Masses().PreviousPosition(m)[x]))
          << m;
    }
  }
  for (int l = 0; l < a.LinkCount(); ++l) {
    ASSERT_EQ(a.Links().Id(l), b.Links().Id(l)) << l;
    ASSERT_EQ(a.Links().Mass1(l), b.Links().Mass1(l)) << l;
    ASSERT_EQ(a.Links().Mass2(l), b.Links().Mass2(l)) << l;
    ASSERT_EQ(a.Directory().LinkName(l), b.Directory().LinkName(l)) << l;
    ASSERT_EQ(a.Links().Kind(l), b.Links().Kind(l)) << l;
    for (auto get :
         {&LinkView<double>::Stiffness, &LinkView<double>::Damping,
          &LinkView<double>::GroundDamping, &LinkView<double>::RestLength,
          &LinkView<double>::MinLength, &LinkView<double>::MaxLength, &LinkView<double>::Power})
      ASSERT_EQ(Bits((a.Links().*get)(l)), Bits((b.Links().*get)(l))) << l;
  }
}

MassDef Mass(const std::string& name, double m, bool mobile, std::vector<double> x) {
  MassDef d;
  d.name = name;
  d.mass = m;
  d.mobile = mobile;
  d.position.assign(x.begin(), x.end());
  return d;
}

LinkDef Link(const std::string& name, int a, int b, double k, double d) {
  LinkDef l;
  l.name = name;
  l.mass1 = a;
  l.mass2 = b;
  l.stiffness = k;
  l.damping = d;
  return l;
}

Model<double> Loaded(const std::string& text) {
  const SceneDef def = LoadSceneText(text, "big.toml");
  return BuildSceneModel<double>(def, def.integrator, def.substeps);
}

TEST(BigScene, ChainOnALineIsTheModelBuiltMassByMass) {
  const Model<double> loaded = Loaded(
      "[model]\ndims = 3\n[[generate]]\ntype = \"chain\"\nname = \"str\"\ncount = 1000\n"
      "mass = 0.25\nstart = [-2.5, 0.125, 3]\nstep = [0.1, -0.003, 0]\nfixed_ends = true\n"
      "link = { stiffness = 0.01, damping = 0.002, name = \"spring\" }\n");
  Model<double> ref(3);
  const double start[] = {-2.5, 0.125, 3}, step[] = {0.1, -0.003, 0};
  for (int i = 0; i < 1000; ++i) {
    std::vector<double> x(3);
    for (int a = 0; a < 3; ++a) x[a] = start[a] + i * step[a];
    ref.AddMass(Mass("str", 0.25, i != 0 && i != 999, x));
  }
  for (int i = 1; i < 1000; ++i) ref.AddLink(Link("spring", i - 1, i, 0.01, 0.002));
  ExpectSameModel(loaded, ref);
}

TEST(BigScene, RandomChainAfterOtherMassesIsTheModelBuiltMassByMass) {
  // A mass first: the chain's creation numbers start at 1.
  const Model<double> loaded = Loaded(
      "[model]\ndims = 2\n[[mass]]\nname = \"hub\"\nposition = [0.5, 0.5]\nmobile = false\n"
      "[[generate]]\ntype = \"chain\"\ncount = 300\nlayout = \"random\"\nseed = 7\n"
      "box_min = [-3, 1]\nbox_max = [2, 4]\nlink = { stiffness = 0.5 }\n");
  Model<double> ref(2);
  ref.AddMass(Mass("hub", 1.0, false, {0.5, 0.5}));
  SplitMix64 rng{7};
  const double lo[] = {-3, 1}, hi[] = {2, 4};
  for (int i = 0; i < 300; ++i) {
    std::vector<double> x(2);
    for (int a = 0; a < 2; ++a) x[a] = lo[a] + (hi[a] - lo[a]) * rng.Uniform();
    ref.AddMass(Mass("", 1.0, true, x));
  }
  for (int i = 1; i < 300; ++i) ref.AddLink(Link("", i, i + 1, 0.5, 0));
  ExpectSameModel(loaded, ref);
}

// A rows x cols grid in `dims` dimensions, as docs/scenes.md lays it out: row by row, each
// mass then its links to the left and up; x and y from origin and spacing, the other axes 0.
Model<double> ReferenceGrid(int dims, int rows, int cols, double ox, double oy, double sx,
                            double sy, bool fixedBorder, bool fixedCorners, bool links) {
  Model<double> ref(dims);
  std::vector<LinkDef> made;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      std::vector<double> x(dims, 0.0);
      x[0] = ox + c * sx;
      x[1] = oy + r * sy;
      const bool border = r == 0 || c == 0 || r == rows - 1 || c == cols - 1;
      const bool corner = (r == 0 || r == rows - 1) && (c == 0 || c == cols - 1);
      ref.AddMass(Mass("net", 2.0, !(fixedBorder && border) && !(fixedCorners && corner), x));
      const int id = r * cols + c;
      if (links && c > 0) made.push_back(Link("", id - 1, id, 0.03, 0.001));
      if (links && r > 0) made.push_back(Link("", id - cols, id, 0.03, 0.001));
    }
  for (const LinkDef& l : made) ref.AddLink(l);
  return ref;
}

TEST(BigScene, GridsAreTheModelBuiltMassByMass) {
  ExpectSameModel(
      Loaded("[model]\ndims = 2\n[[generate]]\ntype = \"grid\"\nname = \"net\"\nmass = 2\n"
             "rows = 40\ncols = 25\norigin = [-1, 2]\nspacing = [0.05, 0.3]\n"
             "fixed_border = true\nlink = { stiffness = 0.03, damping = 0.001 }\n"),
      ReferenceGrid(2, 40, 25, -1, 2, 0.05, 0.3, true, false, true));
  // 6-D without links: the shape of the fuzz inputs that were hangs (rows only, cols 5).
  ExpectSameModel(
      Loaded("[model]\ndims = 6\n[[generate]]\ntype = \"grid\"\nname = \"net\"\nmass = 2\n"
             "rows = 2000\nfixed_corners = true\n"),
      ReferenceGrid(6, 2000, 5, 0, 0, 1, 1, false, true, false));
}

TEST(BigScene, NamesOfGeneratedMassesResolveWhenTheMirrorIsMadeLate) {
  // The [[link]] by name is the first reference: the loader mirrors the 3 + 50 masses then.
  const Model<double> loaded = Loaded(
      "[model]\ndims = 1\n[[mass]]\nname = \"a\"\nposition = [-1]\n[[mass]]\nname = \"b\"\n"
      "position = [-2]\n[[mass]]\nname = \"a\"\nposition = [-3]\n"
      "[[generate]]\ntype = \"chain\"\nname = \"c\"\ncount = 50\n"
      "[[link]]\nmass1 = \"a\"\nmass2 = \"c\"\nstiffness = 0.2\n"
      "[[link]]\nmass1 = 1\nmass2 = 52\ndamping = 0.1\n");
  Model<double> ref(1);
  ref.AddMass(Mass("a", 1, true, {-1}));
  ref.AddMass(Mass("b", 1, true, {-2}));
  ref.AddMass(Mass("a", 1, true, {-3}));
  for (int i = 0; i < 50; ++i) ref.AddMass(Mass("c", 1, true, {static_cast<double>(i)}));
  for (int a : {0, 2})
    for (int c = 3; c < 53; ++c) ref.AddLink(Link("", a, c, 0.2, 0));
  ref.AddLink(Link("", 1, 52, 0, 0.1));
  ExpectSameModel(loaded, ref);
}

TEST(BigScene, AGeneratedMassBeyondTheGuardIsRefusedWithItsField) {
  // The 12th mass is at 1.1e9, beyond the guard's 1e9: refused as AddMass refuses it.
  try {
    LoadSceneText("[model]\ndims = 1\n[[generate]]\ntype = \"chain\"\ncount = 20\nstep = [1e8]\n",
                  "big.toml");
    ADD_FAILURE() << "loaded";
  } catch (const ScriptError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("big.toml:"), std::string::npos) << what;
    EXPECT_NE(what.find("generate[0].type: mass position beyond the guard limit"),
              std::string::npos)
        << what;
  }
}

TEST(BigScene, CopyWithRoomIsACopyWithThatRoom) {
  Model<double> m = ReferenceGrid(3, 30, 30, 0, 0, 1, 1, true, false, true);
  m.SetLinkKind(5, LinkKind::kTangential, std::vector<double>{0, 0, 1});
  m.Step();
  Model<double>::Capacity room = m.Capacities();
  room.masses += 100;
  room.links += 300;
  room.sideRows += 7;
  room.names += 5;
  Model<double> plain = m;
  plain.ReserveCapacity(room);
  Model<double> once = Model<double>::CopyWithRoom(m, room);
  const auto a = plain.Capacities(), b = once.Capacities();
  EXPECT_EQ(a.masses, b.masses);
  EXPECT_EQ(a.links, b.links);
  EXPECT_EQ(a.sideRows, b.sideRows);
  EXPECT_GE(b.names, room.names);
  EXPECT_EQ(plain.MassCapacity(), once.MassCapacity());
  EXPECT_EQ(plain.LinkCapacity(), once.LinkCapacity());
  ExpectSameModel(plain, once);
  for (int t = 0; t < 20; ++t) {
    plain.Step();
    once.Step();
  }
  for (int i = 0; i < m.MassCount() * m.Dims(); ++i)
    ASSERT_EQ(Bits(plain.Masses().Positions()[i]), Bits(once.Masses().Positions()[i])) << i;
}

TEST(BigScene, TheMemoryEstimateBoundsWhatALoadReserves) {
  // engine/defs.h SceneBytesEstimate, the 1 GiB check of a scene (docs/scenes.md, "Limits"):
  // it bounds the definition's tables (their capacities, and coordinates beyond the inline 3
  // on the heap, 16 B of malloc's header each) and the live model's arrays after a tick
  // (Model::MemoryBytes: the integrator's rows are made then), for every integrator, chains
  // with and without links and grids, 1 to 32 dims; and it is not loose by more than 2x, so
  // that the limit is not far below what the machine could hold. The estimate before this
  // one (96 + 64 dims a mass, 160 + 16 dims a link) was under a 1-D chain's 408 B a mass:
  // 3.19 million masses and links took 1.3 GB.
  const char* kIntegrators[] = {"msd", "centred", "symplectic-euler", "verlet", "rk4"};
  for (const char* integrator : kIntegrators)
    for (int dims : {1, 2, 3, 4, 6, 13, 32})
      for (int shape = 0; shape < 3; ++shape) {
        if (shape == 2 && dims < 2) continue;
        const std::string generator = shape == 2 ? "type = \"grid\"\nrows = 100\ncols = 200\n"
                                                 : "type = \"chain\"\ncount = 20000\n";
        const std::string text = "[model]\ndims = " + std::to_string(dims) + "\nintegrator = \"" +
                                 integrator + "\"\n[[generate]]\n" + generator +
                                 (shape > 0 ? "link = { stiffness = 0.1 }\n" : "");
        SCOPED_TRACE(text);
        const SceneDef def = LoadSceneText(text, "big.toml");
        double bytes = static_cast<double>(def.masses.capacity() * sizeof(MassDef) +
                                           def.links.capacity() * sizeof(LinkDef));
        for (const MassDef& m : def.masses)
          if (m.position.capacity() > 3) bytes += 8.0 * m.position.capacity() + 16.0;
        Model<double> model = BuildSceneModel<double>(def, def.integrator, def.substeps,
                                                      def.reserveMasses, def.reserveLinks);
        model.Step();
        bytes += static_cast<double>(model.MemoryBytes());
        const double estimate = static_cast<double>(
            SceneBytesEstimate(static_cast<long long>(def.masses.size()),
                               static_cast<long long>(def.links.size()), dims, def.integrator));
        EXPECT_LE(bytes, estimate);
        EXPECT_LE(estimate, 2.0 * bytes);
      }
}

// The largest scenes the 1 GiB check took before the slot form (docs/performance.md, issue 11)
// are still within it: the slot form's room is counted only up to kMaxSlotFormElements. (The
// first estimate with it refused both.)
TEST(BigScene, TheSlotFormLeavesTheLargestScenesWithinTheBound) {
  EXPECT_LE(SceneBytesEstimate(2'000'000, 1'999'999, 1, IntegratorKind::kMsd), kMaxSceneBytes);
  EXPECT_LE(SceneBytesEstimate(1080LL * 1080, 2LL * 1080 * 1079, 2, IntegratorKind::kMsd),
            kMaxSceneBytes);
  // Up to the bound it is counted; one mass more and it is not (the model then keeps the
  // incidence lists), so the estimate drops although the scene grew.
  constexpr long long half = kMaxSlotFormElements / 2;
  EXPECT_GT(SceneBytesEstimate(half, half, 3, IntegratorKind::kMsd),
            SceneBytesEstimate(half + 1, half, 3, IntegratorKind::kMsd));
}

TEST(BigScene, AnEditOfAPlayerWhoseCopyIsMadeLateLandsLikeAnother) {
  // The player's edit copy is made at the first edit, from the state at load brought to the
  // tick: an edit after some ticks of a scripted change lands as it did with the early copy.
  SceneDef def = LoadSceneText(
      "[model]\ndims = 1\ntick_rate = 1000\n[[generate]]\ntype = \"chain\"\nname = \"c\"\n"
      "count = 10\nlink = { stiffness = 0.1 }\n",
      "big.toml");
  ScenePlayer player(std::make_shared<const Scene>(std::move(def)), 48000, 64);
  std::vector<float> out(64);
  for (int b = 0; b < 20; ++b) player.Process({}, out, 64);
  EXPECT_EQ(player.EditedElements(), 10u + 9u);
  CommandGate gate(player, [&](const SceneCommand& c, std::int64_t) {
    player.Apply(c);
    return true;
  });
  ASSERT_EQ(gate.Edit("link c 0 9 0.5 0"), "");
  player.CollectEdits();
  EXPECT_EQ(player.EditedElements(), 10u + 10u);
  EXPECT_EQ(player.EditsInstalled() + player.EditsRebuiltInPlace(), 1u);
}

}  // namespace
}  // namespace msd
