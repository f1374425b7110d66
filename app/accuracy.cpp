// `msdsynth accuracy [--quick] [-o table.csv] [--prewarp FILE.csv] [--divergence FILE.csv]`:
// the speed-against-accuracy sweep of issue 6 (engine/analysis/accuracy.h, docs/accuracy.md).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/output_file.h"
#include "app/progress.h"
#include "engine/analysis/accuracy.h"

namespace msd::app {

Runner AddAccuracyCommand(CLI::App& app) {
  struct Options {
    bool quick = false;
    std::string out;
    std::string prewarp, divergence;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "accuracy",
      "Sweep integrators x precision x substeps: frequency, decay, energy, modes, cost");
  sub->add_flag("--quick", o->quick, "A few thousand ticks and two integrators (for tests)");
  sub->add_option("-o,--output", o->out, "The sweep's CSV (default: stdout)");
  sub->add_option("--prewarp", o->prewarp, "Also write the pre-warping CSV here");
  sub->add_option("--divergence", o->divergence, "Also write the float-vs-double CSV here");
  sub->add_flag("--quiet", o->quiet, "No progress line and no summary line");
  return [o]() {
    // No input files: the outputs are checked against each other before the sweep runs.
    CheckOutputs({o->out, o->prewarp, o->divergence});
    Progress progress("accuracy", o->quiet);
    const analysis::SweepOptions options =
        o->quick ? analysis::SweepOptions::Quick() : analysis::SweepOptions{};
    // The sweep names each configuration as it starts; how many there are, it does not say.
    const auto results =
        analysis::RunSweep(options, [&](const std::string& what) { progress.Update(0.0, what); });
    progress.Clear();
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
    if (!o->quiet) {
      std::string wrote = o->out.empty() ? "the sweep to standard output" : o->out;
      if (!o->prewarp.empty()) wrote += ", " + o->prewarp;
      if (!o->divergence.empty()) wrote += ", " + o->divergence;
      std::fprintf(stderr, "msdsynth: accuracy: wrote %s: %zu configurations; %.1f s\n",
                   wrote.c_str(), results.size(), progress.Seconds());
    }
    return 0;
  };
}

}  // namespace msd::app
