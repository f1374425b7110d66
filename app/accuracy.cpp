// `msdsynth accuracy [--quick] [-o table.csv] [--prewarp FILE.csv] [--divergence FILE.csv]`:
// the speed-against-accuracy sweep of issue 6 (engine/analysis/accuracy.h, docs/accuracy.md).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/output_file.h"
#include "engine/analysis/accuracy.h"

namespace msd::app {

Runner AddAccuracyCommand(CLI::App& app) {
  struct Options {
    bool quick = false;
    std::string out;
    std::string prewarp, divergence;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "accuracy",
      "Sweep integrators x precision x substeps: frequency, decay, energy, modes, cost");
  sub->add_flag("--quick", o->quick, "A few thousand ticks and two integrators (for tests)");
  sub->add_option("-o,--output", o->out, "The sweep's CSV (default: stdout)");
  sub->add_option("--prewarp", o->prewarp, "Also write the pre-warping CSV here");
  sub->add_option("--divergence", o->divergence, "Also write the float-vs-double CSV here");
  return [o]() {
    // No input files: the outputs are checked against each other before the sweep runs.
    CheckOutputs({o->out, o->prewarp, o->divergence});
    const auto start = std::chrono::steady_clock::now();
    const analysis::SweepOptions options =
        o->quick ? analysis::SweepOptions::Quick() : analysis::SweepOptions{};
    const auto results = analysis::RunSweep(options, [](const std::string& what) {
      std::fprintf(stderr, "accuracy: %s\n", what.c_str());
    });
    {
      OutputFile out(o->out);
      analysis::WriteSweepCsv(out.get(), results);
      out.Commit();
    }
    if (!o->prewarp.empty()) {
      OutputFile out(o->prewarp);
      analysis::WritePrewarpCsv(out.get(), o->quick ? 4096 : 1 << 16);
      out.Commit();
    }
    if (!o->divergence.empty()) {
      OutputFile out(o->divergence);
      analysis::WriteDivergenceCsv(out.get(), o->quick ? 10000 : 1000000);
      out.Commit();
    }
    std::fprintf(stderr, "accuracy: done in %.1f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
  };
}

}  // namespace msd::app
