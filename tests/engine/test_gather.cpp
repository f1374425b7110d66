// The gathered layout (engine/gather_kernels.h, issue 29) against the scattering kernels
// (Model::SetGatherLayout kOff), and N threads against one: each mass's forces are summed in
// link order with the same operations either way, so the positions are the same bits at every
// tick. Scenes with every class of link: a grid made mass by mass (gathers: its row and column
// links alternate), stride-1 runs, links with ground damping (alone, and with P != 1), a
// length limit, random links, fixed masses, walls and force messages.
#include <gtest/gtest.h>

#include <sched.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

#include "engine/model.h"
#include "engine/model_debug.h"
#include "engine/tick_threads.h"
#include "test_util.h"

namespace msd::test {
namespace {

template <typename S>
Model<S> PlateScene(int dims, IntegratorKind kind, int width = 7, int rows = 6) {
  Model<S> model(dims, kind);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < width; ++c) {
      std::vector<double> x(dims);
      for (int a = 0; a < dims; ++a) x[a] = jitter(rng);
      x[0] += c;
      if (dims > 1) x[1] += r;
      const bool border = r == 0 || c == 0 || r == rows - 1 || c == width - 1;
      const int i = r * width + c;
      model.AddMass(Mass(1.0 + 0.1 * (i % 3), !border || (i % 5 == 0), x));
      // As the grid generator: the link to the left, then the one above (so no runs).
      if (c > 0) model.AddLink(WithRest(Link(i - 1, i, 0.05, 0.01), 0.9));
      if (r > 0) model.AddLink(WithRest(Link(i - width, i, 0.04, 0.02), 0.8));
    }
  const int masses = width * rows;
  for (int i = 0; i + 1 < masses; ++i)  // a chain through every mass: one stride-1 run
    model.AddLink(WithRest(Link(i, i + 1, 0.01, 0.003), 1.0));
  std::uniform_int_distribution<int> pick(0, masses - 1);
  for (int n = 0; n < 10; ++n) {
    const int a = pick(rng), b = pick(rng);
    if (a != b) model.AddLink(Link(a, b, 0.01, 0.005));
  }
  // Ground damping on every fifth link; P = 1.5 and a maximum length on two of them.
  for (int l = 0; l < model.LinkCount(); l += 5) model.SetGroundDamping(l, S(0.003));
  model.SetPower(3, S(1.5));
  model.SetMaxLength(7, S(1.05));
  model.SetWallMin(0, S(-0.25));
  for (int i = 0; i < masses; i += 4) model.SetSpeed(i, dims - 1, S(0.05));
  return model;
}

// Steps both models `ticks` times with the same force messages, the same bits at every tick.
template <typename S>
void ExpectSameBits(Model<S>& a, Model<S>& b, int ticks, const char* what) {
  const std::uint64_t start = HashPositions(a);
  for (int t = 0; t < ticks; ++t) {
    if (t % 37 == 5) {
      a.AddForce(9, 0, S(0.2));
      b.AddForce(9, 0, S(0.2));
    }
    a.Step();
    b.Step();
    ASSERT_EQ(HashPositions(a), HashPositions(b)) << what << ", tick " << t;
  }
  EXPECT_NE(HashPositions(a), start) << what << ": the scene moves";
  EXPECT_EQ(a.GuardEvents(), 0u);
}

class GatherLayoutWidths : public ::testing::TestWithParam<int> {};

TEST_P(GatherLayoutWidths, GivesTheScatteringKernelsBits) {
  const int dims = GetParam();
  for (IntegratorKind kind :
       {IntegratorKind::kMsd, IntegratorKind::kCentredDamping, IntegratorKind::kSymplecticEuler,
        IntegratorKind::kVelocityVerlet, IntegratorKind::kRk4}) {
    Model<double> scattered = PlateScene<double>(dims, kind);
    Model<double> gathered = PlateScene<double>(dims, kind);
    ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
    ModelDebug::SetGatherLayout(gathered, GatherLayout::kOn);
    ASSERT_FALSE(ModelDebug::UsesGatherLayout(scattered));
    ASSERT_TRUE(ModelDebug::UsesGatherLayout(gathered));
    ExpectSameBits(scattered, gathered, 400, "double");
  }
  Model<float> scattered = PlateScene<float>(dims, IntegratorKind::kMsd);
  Model<float> gathered = PlateScene<float>(dims, IntegratorKind::kMsd);
  ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
  ModelDebug::SetGatherLayout(gathered, GatherLayout::kOn);
  ExpectSameBits(scattered, gathered, 400, "float");
}

TEST_P(GatherLayoutWidths, EveryInstructionSetGivesTheSameBits) {
  for (KernelIsa isa : {KernelIsa::kAvx2, KernelIsa::kAvx512}) {
    if (!KernelIsaAvailable(isa)) continue;
    Model<double> baseline = PlateScene<double>(GetParam(), IntegratorKind::kMsd);
    Model<double> wide = PlateScene<double>(GetParam(), IntegratorKind::kMsd);
    ModelDebug::SetGatherLayout(baseline, GatherLayout::kOff);
    ASSERT_TRUE(ModelDebug::SetKernelIsa(baseline, KernelIsa::kBaseline));
    ModelDebug::SetGatherLayout(wide, GatherLayout::kOn);
    ASSERT_TRUE(ModelDebug::SetKernelIsa(wide, isa));
    ExpectSameBits(baseline, wide, 300, KernelIsaName(isa).data());
  }
}

INSTANTIATE_TEST_SUITE_P(Widths, GatherLayoutWidths, ::testing::Values(1, 2, 3, 5, 13));

TEST(GatherLayout, AutoTakesItWhereMostLinksHaveGroundDamping) {
  Model<double> plate(2);
  for (int i = 0; i < 16; ++i) {
    plate.AddMass(Mass(1, i % 4 != 0, {double(i % 4), double(i / 4)}));
    if (i % 4 > 0) plate.AddLink(Link(i - 1, i, 0.1, 0.01));
    if (i >= 4) plate.AddLink(Link(i - 4, i, 0.1, 0.01));
  }
  EXPECT_FALSE(ModelDebug::UsesGatherLayout(plate));  // gathers: the scattering kernels are as fast
  for (int l = 0; l < plate.LinkCount(); ++l) plate.SetGroundDamping(l, 0.001);
  EXPECT_TRUE(ModelDebug::UsesGatherLayout(plate));
  Model<double> chain(1);
  for (int i = 0; i < 10; ++i) {
    chain.AddMass(Mass(1, true, {double(i)}));
    if (i > 0) chain.AddLink(Link(i - 1, i, 0.1, 0.01));
  }
  EXPECT_FALSE(ModelDebug::UsesGatherLayout(chain));
}

// The slot form (TickRows::slotRows): 4 slots a mass for a plate, Model::kMaxSlots for the
// scene above (a chain and random links over the grid), none past kMaxSlots links on a mass;
// the same bits as the scattering kernels in each case.
TEST(GatherSlots, TakesFourOrEightSlotsAndNoneForAHub) {
  Model<double> plate = PlateScene<double>(3, IntegratorKind::kMsd);
  Model<double> grid(3);
  for (int i = 0; i < 36; ++i) {
    grid.AddMass(Mass(1, i % 6 != 0, {double(i % 6), double(i / 6), 0.01 * (i % 5)}));
    if (i % 6 > 0) grid.AddLink(WithRest(Link(i - 1, i, 0.1, 0.01), 0.9));
    if (i >= 6) grid.AddLink(WithRest(Link(i - 6, i, 0.1, 0.01), 0.9));
  }
  Model<double> hub(3);
  for (int i = 0; i < 12; ++i) {
    hub.AddMass(Mass(1, i != 0, {std::cos(i * 0.5), std::sin(i * 0.5), 0.1 * i}));
    if (i > 0) hub.AddLink(WithRest(Link(0, i, 0.1, 0.01), 0.5));  // 11 links on mass 0
  }
  hub.SetSpeed(3, 2, 0.05);
  grid.SetSpeed(14, 2, 0.05);
  const std::pair<Model<double>*, int> cases[] = {{&plate, 8},  // Model::kMaxSlots
                                                  {&grid, 4},
                                                  {&hub, 0}};
  for (auto [model, slots] : cases) {
    Model<double> scattered = *model;
    ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
    ModelDebug::SetGatherLayout(*model, GatherLayout::kOn);
    ASSERT_TRUE(ModelDebug::UsesGatherLayout(*model));
    EXPECT_EQ(ModelDebug::SlotsPerMass(*model), slots);
    ExpectSameBits(scattered, *model, 300, "slots");
  }
}

// What the slot form copies onto its rows (masses, mobility, walls, ground damping) follows
// the setters mid-run, and a change of integrator leaves it.
TEST(GatherSlots, FollowsTheSettersMidRun) {
  Model<double> scattered = PlateScene<double>(3, IntegratorKind::kMsd);
  Model<double> slotted = PlateScene<double>(3, IntegratorKind::kMsd);
  ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
  ModelDebug::SetGatherLayout(slotted, GatherLayout::kOn);
  ASSERT_GT(ModelDebug::SlotsPerMass(slotted), 0);
  ExpectSameBits(scattered, slotted, 50, "before");
  for (Model<double>* m : {&scattered, &slotted}) {
    m->SetMass(8, 3.5);
    m->SetWallMax(2, 0.02);
    m->SetGroundDamping(2, 0.01);
    m->SetGroundDamping(5, 0.0);
    m->SetMobile(9, false);
  }
  ExpectSameBits(scattered, slotted, 100, "after the setters");
  for (Model<double>* m : {&scattered, &slotted}) m->SetMobile(9, true);
  ExpectSameBits(scattered, slotted, 50, "mobile again");
  slotted.SetIntegrator(IntegratorKind::kCentredDamping);
  EXPECT_EQ(ModelDebug::SlotsPerMass(slotted), 0);
}

// A 3-D plate made mass by mass as the grid generator makes it (the link to the left, then the
// one above), its border fixed, every link with ground damping D2 (the membrane preset), no
// walls; struck across the plane.
Model<double> GroundedPlate(int width, int rows, double d2) {
  Model<double> model(3);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < width; ++c) {
      const int i = r * width + c;
      const bool border = r == 0 || c == 0 || r == rows - 1 || c == width - 1;
      model.AddMass(Mass(1.0 + 0.1 * (i % 3), !border, {double(c), double(r), 0.0}));
      if (c > 0) model.AddLink(WithRest(Link(i - 1, i, 0.05, 0.01), 0.5));
      if (r > 0) model.AddLink(WithRest(Link(i - width, i, 0.04, 0.02), 0.5));
    }
  for (int l = 0; l < model.LinkCount(); ++l) model.SetGroundDamping(l, d2);
  for (int i = width + 1; i < width * rows; i += 5) model.SetSpeed(i, 2, 0.05);
  return model;
}

// Ground damping in the slot form: one D2 for each mass's first slots (TickRows::rowGround)
// where every grounded link end has the same D2 and comes first on its mass, each slot's D2
// otherwise; both the scattering kernels' bits, which add each link's -D2 v right after its
// F·d: a mass pass that added the damping terms in another order would differ within ticks.
TEST(GatherSlots, GroundDampingTakesOneD2ARowWhereItCan) {
  Model<double> membrane = GroundedPlate(9, 8, 0.02);
  // Links without ground damping after the grounded ones: a mass's grounded slots still
  // come first (3 of 4, or 4 of 8: the rows hold how many).
  Model<double> withChain = GroundedPlate(9, 8, 0.02);
  for (int i = 0; i + 1 < withChain.MassCount(); i += 3)
    withChain.AddLink(WithRest(Link(i, i + 1, 0.02, 0.004), 0.4));
  // One link with another D2, and a mass whose first link has none: each slot's D2.
  Model<double> twoD2 = GroundedPlate(9, 8, 0.02);
  twoD2.SetGroundDamping(30, 0.01);
  Model<double> notFirst = GroundedPlate(9, 8, 0.02);
  notFirst.SetGroundDamping(0, 0.0);
  // The link whose D2 stays as it is when the others change mid-run (-1: none).
  const std::tuple<Model<double>*, int, int> cases[] = {
      {&membrane, 2, -1}, {&withChain, 2, -1}, {&twoD2, 1, 30}, {&notFirst, 1, 0}};
  for (auto [model, form, keep] : cases) {
    Model<double> scattered = *model;
    ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
    ASSERT_FALSE(ModelDebug::UsesGatherLayout(scattered));
    ASSERT_TRUE(ModelDebug::UsesGatherLayout(*model));  // auto: ground damping on most links
    ASSERT_GT(ModelDebug::SlotsPerMass(*model), 0);
    EXPECT_EQ(ModelDebug::SlotGroundForm(*model), form);
    for (int t = 0; t < 100; ++t) scattered.Step(), model->Step();
    // Mid-run, the rows follow a setter: the grid's D2 changed.
    for (Model<double>* m : {&scattered, model})
      for (int l = 0; l < 8 * 8 + 9 * 7; ++l)
        if (l != keep) m->SetGroundDamping(l, 0.03);
    EXPECT_EQ(ModelDebug::SlotGroundForm(*model), form);
    ExpectSameBits(scattered, *model, 300, form == 2 ? "one D2 a row" : "each slot's D2");
  }
}

// The mass pass's clamp: two numbers where every axis has the same walls (the default, and
// here [-3, 3] on every axis, which the plate's far masses hit), each row's where they differ.
TEST(GatherSlots, OneWallForEveryAxisClampsAsEachRowsWalls) {
  for (bool same : {true, false}) {
    Model<double> slotted = GroundedPlate(9, 8, 0.02);
    for (int c = 0; c < 3; ++c) {
      slotted.SetWallMin(c, -3.0);
      slotted.SetWallMax(c, same || c != 1 ? 3.0 : 2.5);
    }
    Model<double> scattered = slotted;
    ModelDebug::SetGatherLayout(scattered, GatherLayout::kOff);
    ASSERT_GT(ModelDebug::SlotsPerMass(slotted), 0);
    ExpectSameBits(scattered, slotted, 200, same ? "one wall" : "each row's walls");
  }
}

// N threads in the slot form against the scattering kernels on one thread: each thread's masses
// read their own slots, which the links of any thread wrote, in each mass's link order. The
// 50 x 40 scene of PlateScene (8 slots, each slot's ground damping, walls, force messages),
// and a grounded plate of 64 x 40 (4 slots, one D2 a row, no walls).
TEST(TickThreadsModel, ThreadsInTheSlotFormGiveTheScatteringKernelsBits) {
  for (int threads : {2, 3, 4}) {
    TickThreads pool(threads);
    for (int scene = 0; scene < 2; ++scene) {
      auto make = [scene] {
        return scene == 0 ? PlateScene<double>(3, IntegratorKind::kMsd, 50, 40)
                          : GroundedPlate(64, 40, 0.02);
      };
      Model<double> one = make();
      Model<double> many = make();
      ModelDebug::SetGatherLayout(one, GatherLayout::kOff);
      ModelDebug::SetGatherLayout(many, GatherLayout::kOn);
      many.SetThreads(&pool);
      ASSERT_EQ(many.ThreadsUsed(), threads);
      ASSERT_FALSE(ModelDebug::UsesGatherLayout(one));
      ASSERT_EQ(ModelDebug::SlotsPerMass(many), scene == 0 ? 8 : 4);
      EXPECT_EQ(ModelDebug::SlotGroundForm(many), scene == 0 ? 1 : 2);
      ExpectSameBits(one, many, 150, scene == 0 ? "threads, PlateScene" : "threads, grounded");
    }
  }
}

// N threads against one, at sizes over the threshold (Model::kMinThreadedElements).
TEST(TickThreadsModel, ThreadsGiveOneThreadsBits) {
  for (int threads : {2, 3, 4}) {
    TickThreads pool(threads);
    Model<double> one = PlateScene<double>(3, IntegratorKind::kMsd, 50, 40);
    Model<double> many = PlateScene<double>(3, IntegratorKind::kMsd, 50, 40);
    ModelDebug::SetGatherLayout(one, GatherLayout::kOn);
    many.SetThreads(&pool);
    ASSERT_EQ(many.ThreadsUsed(), threads);
    ASSERT_EQ(one.ThreadsUsed(), 1);
    ExpectSameBits(one, many, 200, "threads");
  }
}

TEST(TickThreadsModel, ASmallModelStaysOnOneThread) {
  TickThreads pool(2);
  Model<double> small = PlateScene<double>(3, IntegratorKind::kMsd);
  small.SetThreads(&pool);
  EXPECT_EQ(small.ThreadsUsed(), 1);
  Model<double> big = PlateScene<double>(3, IntegratorKind::kMsd, 50, 40);
  big.SetThreads(&pool);
  EXPECT_EQ(big.ThreadsUsed(), 2);
  big.SetIntegrator(IntegratorKind::kRk4);  // threads tick the report's scheme only
  EXPECT_EQ(big.ThreadsUsed(), 1);
  const Model<double> copy = big;  // a copy has no threads
  Model<double> copied = copy;
  copied.SetIntegrator(IntegratorKind::kMsd);
  EXPECT_EQ(copied.ThreadsUsed(), 1);
}

TEST(TickThreadsPool, RunsEveryPhaseOnEveryThreadWithABarrierBetween) {
  TickThreads pool(3);
  struct Ctx {
    std::atomic<int> done[2];
    int seenBefore[3] = {-1, -1, -1};
  } ctx{};
  auto job = [](void* p, int thread, int phase) {
    Ctx& c = *static_cast<Ctx*>(p);
    if (phase == 1) c.seenBefore[thread] = c.done[0].load();  // all of phase 0 is done
    c.done[phase].fetch_add(1);
  };
  for (int run = 0; run < 1000; ++run) {
    ctx.done[0] = 0;
    ctx.done[1] = 0;
    pool.Run(job, &ctx, 2);
    ASSERT_EQ(ctx.done[1].load(), 3);
    for (int t = 0; t < 3; ++t) ASSERT_EQ(ctx.seenBefore[t], 3) << "run " << run;
  }
}

// In `play` the workers run at the audio thread's priority: they take the caller's policy the
// first time a new thread calls Run. SCHED_BATCH stands for SCHED_FIFO here (a test has no right
// to real-time priority; any thread may take SCHED_BATCH).
TEST(TickThreadsPool, WorkersTakeTheCallersSchedulingPolicy) {
  TickThreads pool(2);
  auto nothing = [](void*, int, int) {};
  pool.Run(nothing, nullptr, 1);
  ASSERT_EQ(pool.WorkerPolicy(0), SCHED_OTHER);
  std::thread caller([&] {
    sched_param param{};
    ASSERT_EQ(sched_setscheduler(0, SCHED_BATCH, &param), 0);
    pool.Run(nothing, nullptr, 1);
  });
  caller.join();
  EXPECT_EQ(pool.WorkerPolicy(0), SCHED_BATCH);
  pool.Run(nothing, nullptr, 1);  // back on this thread: its policy again
  EXPECT_EQ(pool.WorkerPolicy(0), SCHED_OTHER);
}

}  // namespace
}  // namespace msd::test
