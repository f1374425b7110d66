// Faust mi.lib against msdsynth on the same string: N mobile masses between two grounds,
// springDamper links K = 0.3, D = 0.002, double precision. Both tick 64 samples per
// iteration; the counter ns_per_elem is per element-update (a mass or a link, per tick).
// Built by scripts/faust_bench.sh, which generates faust_string.h with Faust; the generated
// code is not committed and this is not part of the CMake build or CI.
#define FAUSTFLOAT double  // the generated code runs in double (faust -double)
#include <benchmark/benchmark.h>

#include <faust/dsp/dsp.h>
#include <faust/gui/UI.h>
#include <faust/gui/meta.h>

#include <vector>

#include "engine/mass_def.h"
#include "engine/model.h"

#include "faust_string.h"  // generated: class FaustString

#ifndef MSD_FAUST_MASSES
#define MSD_FAUST_MASSES 100
#endif

namespace {

constexpr int kMobile = MSD_FAUST_MASSES;
constexpr int kElements = (kMobile + 2) + (kMobile + 1);  // masses (with grounds) + links
constexpr int kBlock = 64;

void SetCounters(benchmark::State& state) {
  state.counters["ns_per_elem"] = benchmark::Counter(
      double(kElements) * kBlock * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FaustMiString(benchmark::State& state) {
  FaustString dsp;
  dsp.init(48000);
  std::vector<double> out(kBlock);
  double* outputs[] = {out.data()};
  for (auto _ : state) {
    dsp.compute(kBlock, nullptr, outputs);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state);
}

void BM_MsdsynthString(benchmark::State& state) {
  msd::Model<double> m(1);
  m.Reserve(kMobile + 2, kMobile + 1);
  for (int i = 0; i < kMobile + 2; ++i) {
    msd::MassDef def;
    def.mobile = i != 0 && i != kMobile + 1;
    def.position = {double(i)};
    m.AddMass(def);
  }
  for (int i = 0; i < kMobile + 1; ++i) {
    msd::LinkDef def;
    def.mass1 = i;
    def.mass2 = i + 1;
    def.stiffness = 0.3;
    def.damping = 0.002;
    m.AddLink(def);
  }
  m.AddForce(8, 0, 0.01);
  std::vector<double> out(kBlock);
  for (auto _ : state) {
    for (int t = 0; t < kBlock; ++t) {
      m.Step();
      out[t] = m.Masses().Position(3, 0);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state);
}

BENCHMARK(BM_FaustMiString);
BENCHMARK(BM_MsdsynthString);

}  // namespace

BENCHMARK_MAIN();
