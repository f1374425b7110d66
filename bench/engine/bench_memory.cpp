// Peak memory per element of the engine's scenes at 10^6 elements. For each scene a child
// process builds the model and reports Model::MemoryBytes() and the growth of its resident
// set (VmRSS, /proc/self/status) per element, so allocator overhead is counted too.
// Usage: bench_engine_memory [ELEMENTS]
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "bench/engine/scenes.h"
#include "engine/integrator_names.h"

namespace msd::bench {
namespace {

long ResidentKiB() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

template <typename S>
void Measure(Topology t, int dims, int elements, IntegratorKind k) {
  const long before = ResidentKiB();
  Model<S> m = MakeScene<S>(t, dims, elements, k);
  m.Run(2);  // scratch the tick allocates lazily, if any, is counted
  const long after = ResidentKiB();
  const double n = m.MassCount() + m.LinkCount();
  std::printf(
      "%-7s %-4s d%-3d %-10s %9.0f elements  %7.1f B/elem (MemoryBytes)  %7.1f B/elem (RSS)\n",
      std::string(TopologyName(t)).c_str(), sizeof(S) == 4 ? "f32" : "f64", dims,
      std::string(IntegratorName(k)).c_str(), n, m.MemoryBytes() / n,
      (after - before) * 1024.0 / n);
}

}  // namespace
}  // namespace msd::bench

int main(int argc, char** argv) {
  using namespace msd::bench;
  const int elements = argc > 1 ? std::atoi(argv[1]) : 1000000;
  for (Topology t : {Topology::kChain, Topology::kGrid, Topology::kRandom})
    for (int dims : {1, 2, 3, 13})
      for (bool isDouble : {false, true}) {
        if (t == Topology::kGrid && dims < 2) continue;
        std::fflush(stdout);
        const pid_t pid = fork();
        if (pid == 0) {  // a fresh heap for each scene
          if (isDouble)
            Measure<double>(t, dims, elements, msd::IntegratorKind::kMsd);
          else
            Measure<float>(t, dims, elements, msd::IntegratorKind::kMsd);
          std::fflush(stdout);
          _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
      }
  return 0;
}
