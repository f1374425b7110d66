// `msdsynth simulate SCENE --ticks N [--every K] [--what pos|speed|force] ...`
// Writes `tick,mass,name,x1,...,xN` CSV with round-trip precision (DESIGN.md).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/output_file.h"
#include "engine/integrator_names.h"
#include "engine/stability.h"
#include "instruments/msd_script.h"
#include "instruments/scene.h"
#include "instruments/scene_model.h"

namespace msd::app {

namespace {

struct SimulateOptions {
  std::string scene;
  std::int64_t ticks = 0;
  std::int64_t every = 1;
  std::string what = "pos";
  std::string integrator;  // empty: the scene's (msd for an msd script)
  int substeps = 0;        // 0: the scene's
  std::string precision;   // empty: the scene's (double for an msd script)
  std::string out;
};

template <typename S>
void WriteRows(std::FILE* f, const Model<S>& model, std::int64_t tick, const std::string& what) {
  // %.17g round-trips a double, %.9g a float.
  const char* fmt = sizeof(S) == sizeof(double) ? ",%.17g" : ",%.9g";
  for (int m = 0; m < model.MassCount(); ++m) {
    std::fprintf(f, "%lld,%d,%s", static_cast<long long>(tick), model.MassId(m),
                 model.MassName(m).c_str());
    for (int a = 0; a < model.Dims(); ++a) {
      const double v = what == "pos"     ? model.Position(m, a)
                       : what == "speed" ? model.Speed(m, a)
                                         : model.Force(m, a);
      std::fprintf(f, fmt, v);
    }
    std::fputc('\n', f);
  }
}

template <typename S>
int Simulate(const SimulateOptions& o, const SceneDef& scene) {
  static const MsdScript kNoScript;
  const MsdScript& script = scene.script ? *scene.script : kNoScript;
  Model<S> model = BuildSceneModel<S>(
      scene, o.integrator.empty() ? scene.integrator : *ParseIntegrator(o.integrator),
      o.substeps > 0 ? o.substeps : scene.substeps);
  for (const auto& w : CheckStability(model))
    std::fprintf(stderr, "%s: warning: %s\n", o.scene.c_str(), w.text.c_str());
  MsdSchedule schedule(script);
  OutputFile out(o.out);
  std::fprintf(out.get(), "tick,mass,name");
  for (int a = 1; a <= model.Dims(); ++a) std::fprintf(out.get(), ",x%d", a);
  std::fputc('\n', out.get());
  for (std::int64_t t = 0;; ++t) {
    if (t % o.every == 0) WriteRows(out.get(), model, t, o.what);
    if (t == o.ticks) break;
    schedule.Before(model, t);  // `at t` messages apply before step t
    model.Step();
  }
  if (model.GuardEvents() > 0)
    std::fprintf(stderr, "%s: warning: guard reset %llu diverged masses (last: mass %d)\n",
                 o.scene.c_str(), static_cast<unsigned long long>(model.GuardEvents()),
                 model.MassId(model.LastGuardMass()));
  out.Commit();
  return 0;
}

}  // namespace

Runner AddSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Run a scene or msd script and write CSV");
  sub->add_option("scene", o->scene, "Scene file or msd script")->required();
  sub->add_option("--ticks", o->ticks, "Number of steps")
      ->required()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--every", o->every, "Emit every K ticks")->check(CLI::PositiveNumber);
  sub->add_option("--what", o->what, "pos, speed or force")
      ->check(CLI::IsMember({"pos", "speed", "force"}));
  std::vector<std::string> names;
  for (const auto& [name, kind] : kIntegratorNames) names.emplace_back(name);
  sub->add_option("--integrator", o->integrator, "Integration scheme")->check(CLI::IsMember(names));
  sub->add_option("--substeps", o->substeps, "Substeps per tick")->check(CLI::Range(1, 1024));
  sub->add_option("--precision", o->precision, "float or double")
      ->check(CLI::IsMember({"float", "double"}));
  sub->add_option("-o,--output", o->out, "Output CSV (default: standard output)");
  return [o] {
    // An msd script, or a scene file's model (its masses, links, walls and included script;
    // its gestures and MIDI belong to render and play).
    const bool isScene = std::filesystem::path(o->scene).extension() == ".toml";
    const SceneDef scene = isScene ? LoadSceneFile(o->scene) : SceneFromMsdScript(o->scene);
    const bool useFloat = o->precision.empty() ? !scene.doublePrecision : o->precision == "float";
    return useFloat ? Simulate<float>(*o, scene) : Simulate<double>(*o, scene);
  };
}

}  // namespace msd::app
