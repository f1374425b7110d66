// A tick plan compiled on a copy of the model, off the audio thread, and swapped into the
// live model (issue 6: a structural edit recompiled off the audio thread): the live model
// then ticks exactly as if it had rebuilt the plan itself.
#include <cstring>

#include "tests/engine/test_util.h"

namespace msd::test {
namespace {

// A 2-D chain of 12 masses (ends fixed) plus a tangential link: runs, gathers and a general
// segment in one plan.
Model<double> InstallChain() {
  Model<double> m(2);
  m.Reserve(12, 12);
  for (int i = 0; i < 12; ++i)
    m.AddMass(Mass(1.0, i != 0 && i != 11, {double(i), 0.1 * (i % 3)}, i % 2 ? "odd" : "even"));
  for (int i = 0; i + 1 < 12; ++i)
    m.AddLink(Link(i, i + 1, 0.2, 0.01, LinkKind::kPlain, {}, "chain"));
  m.AddLink(Link(0, 6, 0.0, 0.05, LinkKind::kTangential, {0.0, 1.0}, "damper"));
  m.AddForce(5, 1, 0.3);
  return m;
}

bool SameBits(const Model<double>& a, const Model<double>& b) {
  const auto pa = a.Masses().Positions(), pb = b.Masses().Positions();
  return pa.size() == pb.size() &&
         std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(double)) == 0;
}

// Edits the model the way a run-time message would: one change of kernel group (P), one
// mass freed from its fixing, one link deleted.
void Edit(Model<double>& m) {
  m.SetPower(3, 2.0);
  m.SetMobile(0, true);
  m.DeleteLink(7);
}

TEST(PlanInstall, OffThreadPlanTicksLikeTheInPlaceRebuild) {
  Model<double> inPlace = InstallChain(), live = InstallChain();
  inPlace.Run(50);
  live.Run(50);
  // The control thread's copy, taken while the structures agree, gets the same edit and
  // compiles the plan; the live model gets the edit and the plan.
  Model<double> copy = live;
  Edit(copy);
  TickPlan plan;
  copy.CompilePlan(plan, live.LinkCapacity(), live.MassCapacity());
  Edit(live);
  Edit(inPlace);
  ASSERT_TRUE(live.InstallPlan(plan));
  for (int t = 0; t < 200; ++t) {
    inPlace.Step();
    live.Step();
  }
  EXPECT_TRUE(SameBits(inPlace, live));
  // And the edit took effect: the model differs from one that was never edited.
  Model<double> unedited = InstallChain();
  unedited.Run(250);
  EXPECT_FALSE(SameBits(unedited, live));
}

TEST(PlanInstall, APlanForAnotherStructureIsRefusedAndTheTickRebuilds) {
  Model<double> live = InstallChain();
  Model<double> copy = live;
  copy.SetPower(3, 2.0);
  TickPlan plan;
  copy.CompilePlan(plan, live.LinkCapacity(), live.MassCapacity());
  live.DeleteLink(7);  // a different change: the versions differ
  EXPECT_NE(plan.structureVersion, live.StructureVersion());
  EXPECT_FALSE(live.InstallPlan(plan));
  EXPECT_FALSE(plan.links.empty());  // left with the caller, untouched
  Model<double> reference = InstallChain();
  reference.DeleteLink(7);
  live.Run(100);
  reference.Run(100);
  EXPECT_TRUE(SameBits(reference, live));
}

TEST(PlanInstall, SwappedPlanKeepsRoomForInPlaceRebuilds) {
  // The plan compiled on the copy reserves the live model's capacity, so a later rebuild in
  // place (a change that did not come through a copy) stays within it.
  Model<double> live = InstallChain();
  Model<double> copy = live;  // a copy's vectors hold only their size
  copy.SetPower(3, 2.0);
  TickPlan plan;
  copy.CompilePlan(plan, live.LinkCapacity(), live.MassCapacity());
  EXPECT_GE(plan.links.capacity(), live.LinkCapacity());
  EXPECT_GE(plan.fixedMasses.capacity(), live.MassCapacity());
  EXPECT_GE(plan.mobileRuns.capacity(), live.MassCapacity() + 1);
}

}  // namespace
}  // namespace msd::test
