// Id -> index (issue 25, finding 6): what looking up a mass and a link by creation number
// costs in a model of N masses where every third creation number was deleted (so ids are not
// indices).
// Each iteration looks up 1,024 ids in a fixed pseudo-random order.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "engine/mass_def.h"
#include "engine/model.h"

namespace {

using msd::IntegratorKind;
using msd::Model;

// N masses in a chain, numbered 0..3N/2: every third creation number was deleted at once
// (deleting the last mass shifts nothing, so building this is linear).
Model<double> Thinned(int masses) {
  Model<double> m(1, IntegratorKind::kMsd);
  m.Reserve(masses + 1, masses);
  msd::MassDef def;
  def.position.assign(1, 0.0);
  for (int i = 0; i < masses; ++i) {
    def.position[0] = i;
    m.AddMass(def);
    if (i % 2 == 1) {
      m.AddMass(def);
      m.DeleteMass(m.MassCount() - 1);
    }
  }
  msd::LinkDef link;
  link.stiffness = 0.1;
  for (int i = 0; i + 1 < masses; ++i) {
    link.mass1 = m.Masses().Id(i);
    link.mass2 = m.Masses().Id(i + 1);
    m.AddLink(link);
  }
  return m;
}

std::vector<int> Probes(int range) {
  std::vector<int> ids(1024);
  std::uint32_t x = 12345;
  for (int& id : ids) {
    x = x * 1664525u + 1013904223u;  // an LCG: the same ids every run
    id = static_cast<int>((x >> 8) % static_cast<std::uint32_t>(range));
  }
  return ids;
}

void BM_MassIndexOfId(benchmark::State& state) {
  const Model<double> m = Thinned(static_cast<int>(state.range(0)));
  const std::vector<int> ids = Probes(m.Directory().NextMassId());
  for (auto _ : state) {
    int sum = 0;
    for (int id : ids) sum += m.Directory().MassIndexOfId(id);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ids.size()));
}

void BM_LinkIndexOfId(benchmark::State& state) {
  const Model<double> m = Thinned(static_cast<int>(state.range(0)));
  const std::vector<int> ids = Probes(m.Directory().NextLinkId());
  for (auto _ : state) {
    int sum = 0;
    for (int id : ids) sum += m.Directory().LinkIndexOfId(id);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ids.size()));
}

BENCHMARK(BM_MassIndexOfId)->RangeMultiplier(100)->Range(100, 100000);
BENCHMARK(BM_LinkIndexOfId)->RangeMultiplier(100)->Range(100, 100000);

}  // namespace

BENCHMARK_MAIN();
