// The flock relinks inside the tick with no allocation (engine/flock.h): 10,000 ticks of a
// flock of 300 birds (the grid, not a small-flock path), 2-D and 3-D, both rules, counted by the
// interposer of rt_interpose.cpp (the same probe the audio callback uses). The probe's own test
// (RtProbe.CountsAllocationAndLockInsideTheCallbackOnly) shows it sees an allocation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/model.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "tests/host/rt_engine.h"

namespace msd::host {
namespace {

std::string FlockScene(int dims, const char* rule) {
  return "[model]\ndims = " + std::to_string(dims) +
         "\n[[generate]]\ntype = \"flock\"\ncount = 300\nspeed = 1\nfield_of_view = 200\n"
         "rule = \"" +
         rule + "\"\n";
}

class RtSafetyFlock : public ::testing::TestWithParam<std::tuple<int, const char*>> {};

TEST_P(RtSafetyFlock, TenThousandTicksAllocateNothing) {
  const auto [dims, rule] = GetParam();
  const SceneDef def = LoadSceneText(FlockScene(dims, rule), "flock.toml");
  Model<double> m = BuildSceneModel<double>(def, def.integrator, def.substeps);
  m.PreparePlan();
  const RtWindow window;
  msd_rt_probe.enter();
  std::uint64_t links = 0;
  for (int t = 0; t < 10000; ++t) {
    m.Step();
    links += static_cast<std::uint64_t>(m.FlockLinkCount());
  }
  msd_rt_probe.leave();
  const RtCounts rt = window.Counts();
  EXPECT_EQ(rt.allocations, 0u);
  EXPECT_EQ(rt.frees, 0u);
  EXPECT_EQ(rt.mutexLocks, 0u);
  // The flock did relink: links every tick, up to birds x neighbours.
  EXPECT_GT(links, 10000u * 150u);
  EXPECT_LE(m.FlockLinkCount(), 900);
  // Not asserted: the 3-D boids case with the default separation (s / distance, unbounded
  // as two birds meet) fired the guard 29 times in 10,000 ticks (issue 18's note). The guard's
  // reset allocates nothing either, which the counts above include.
  RecordProperty("guard_events", static_cast<int>(m.GuardEvents()));
}

INSTANTIATE_TEST_SUITE_P(Flock, RtSafetyFlock,
                         ::testing::Combine(::testing::Values(2, 3),
                                            ::testing::Values("nearest", "boids")),
                         [](const auto& info) {
                           return "d" + std::to_string(std::get<0>(info.param)) + "_" +
                                  std::get<1>(info.param);
                         });

}  // namespace
}  // namespace msd::host
