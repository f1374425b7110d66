// `msdsynth simulate SCENE --ticks N [--every K] [--what pos|speed|force] ...`
// Writes `tick,mass,name,x1,...,xN` CSV with round-trip precision (docs/design.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/output_file.h"
#include "app/progress.h"
#include "engine/integrator_names.h"
#include "engine/stability.h"
#include "engine/tick_threads.h"
#include "instruments/play/physics.h"
#include "instruments/scene/mdl_scene.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"

namespace msd::app {

namespace {

struct SimulateOptions {
  std::string scene;
  std::int64_t ticks = 0;
  std::int64_t every = 1;
  std::string what = "pos";
  std::string integrator;  // empty: the scene's (msd for an msd script)
  int substeps = 0;        // 0: the scene's
  int threads = 0;         // 0: the scene's [model] threads
  std::string precision;   // empty: the scene's (double for an msd script)
  std::string out;
  std::string answers;  // the answers of `get` messages, as CSV
  double rate = 0;      // tick_rate = "audio" scenes: the sample rate they tick at (0: 48 kHz)
  bool strict = false;  // an unstable scene is an error
  bool quiet = false;   // no progress line, no summary line
};

// `get` answers as CSV rows: tick,answer,id,name,v1,...,vK, the answer named as msd's outlet
// names it (massesPos, massesPosNo, linksLenghtsMean, massesPosL, Mass, Link...). A statistic
// has no id or name; a flat list (massesPosL) is a row per mass; infosL a row per element.
class CsvAnswers : public MsdAnswerSink {
 public:
  // Rows have `width` value columns; a shorter answer leaves the rest empty.
  CsvAnswers(std::FILE* f, int width, bool isFloat)
      : f_(f), width_(width), fmt_(isFloat ? ",%.9g" : ",%.17g") {
    if (!f_) return;
    std::fputs("tick,selector,id,name", f_);
    for (int i = 1; i <= width_; ++i) std::fprintf(f_, ",v%d", i);
    std::fputc('\n', f_);
  }
  std::int64_t tick = 0;
  void Answer(const MsdOp& op, int id, const std::string& name, const double* v,
              int count) override {
    if (!f_) return;
    std::fprintf(f_, "%lld,%s,", static_cast<long long>(tick),
                 MsdAnswerName(op.selector, op.form, op.axis));
    if (id >= 0) std::fprintf(f_, "%d", id);
    std::fprintf(f_, ",%s", name.c_str());
    for (int i = 0; i < count; ++i) std::fprintf(f_, fmt_, v[i]);
    for (int i = count; i < width_; ++i) std::fputc(',', f_);
    std::fputc('\n', f_);
  }

 private:
  std::FILE* f_;
  int width_;
  const char* fmt_;
};

// The value columns the script's answers need: N, 2N for linksPos, and infosL's echoes
// (Mass: N + 2; Link: 7 + N, its vector and tail).
int AnswerWidth(const MsdScript& script, int dims) {
  int width = dims;
  for (const auto* list : {&script.atLoad, &script.scheduled})
    for (const MsdLine& m : *list) {
      if (m.message.verb == MsdVerb::kGet && m.message.selector == MsdSelector::kLinksPos)
        width = std::max(width, 2 * dims);
      if (m.message.verb == MsdVerb::kInfos) width = std::max(width, 7 + dims);
    }
  return width;
}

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
  Progress progress("simulate", o.quiet);
  static const MsdScript kNoScript;
  const MsdScript& script = scene.script ? *scene.script : kNoScript;
  Model<S> model = BuildSceneModel<S>(
      scene, o.integrator.empty() ? scene.integrator : *ParseIntegrator(o.integrator),
      o.substeps > 0 ? o.substeps : scene.substeps);
  // One line a link group; --strict: an error, and nothing written.
  // frequency_hz needs a tick rate: a scene file's (not a script's, nor ticks_every's).
  const bool toml = std::filesystem::path(o.scene).extension() == ".toml";
  const double tickRate = toml && scene.clock.everySamples == 0 ? scene.clock.hz : 0.0;
  const auto unstable = SummariseStability(model, tickRate);
  for (const std::string& w : unstable)
    std::fprintf(stderr, "%s: %s: %s\n", o.scene.c_str(), o.strict ? "error" : "warning",
                 w.c_str());
  if (o.strict && !unstable.empty()) return 1;
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  std::optional<TickThreads> pool;  // the workers, made now (before the first tick)
  if (threads > 1) {
    pool.emplace(threads);
    model.SetThreads(&*pool);
    const std::string note =
        ThreadsNote(threads, model.ThreadsUsed(), model.MassCount() + model.LinkCount(),
                    model.Integrator() == IntegratorKind::kMsd);
    if (!o.quiet) std::fprintf(stderr, "%s: %s\n", o.scene.c_str(), note.c_str());
  }
  MsdSchedule schedule(script, model);
  const Model<S> atLoad = model;  // for `reset`
  OutputFile out(o.out);
  std::optional<OutputFile> answersFile;
  if (!o.answers.empty()) answersFile.emplace(o.answers);
  CsvAnswers answers(answersFile ? answersFile->get() : nullptr, AnswerWidth(script, model.Dims()),
                     sizeof(S) == sizeof(float));
  MsdCounters counters;
  std::int64_t rows = 0;
  std::fprintf(out.get(), "tick,mass,name");
  for (int a = 1; a <= model.Dims(); ++a) std::fprintf(out.get(), ",x%d", a);
  std::fputc('\n', out.get());
  for (std::int64_t t = 0;; ++t) {
    if (t % o.every == 0) WriteRows(out.get(), model, t, o.what), rows += model.MassCount();
    if (t == o.ticks) break;
    if ((t & 4095) == 0) progress.Update(static_cast<double>(t) / static_cast<double>(o.ticks));
    answers.tick = t;
    // `at t` messages apply before step t
    schedule.RunBefore(model, t, counters, &answers, [&] { model = atLoad; });
    model.Step();
  }
  if (model.GuardEvents() > 0)
    std::fprintf(stderr, "%s: warning: guard reset %llu diverged masses (last: mass %d)\n",
                 o.scene.c_str(), static_cast<unsigned long long>(model.GuardEvents()),
                 model.MassId(model.LastGuardMass()));
  if (counters.missing + counters.noRoom > 0)
    std::fprintf(stderr, "%s: warning: %llu scheduled messages found no target or no room\n",
                 o.scene.c_str(),
                 static_cast<unsigned long long>(counters.missing + counters.noRoom));
  progress.Clear();
  out.Commit();
  if (answersFile) answersFile->Commit();
  if (!o.quiet && !o.out.empty())
    std::fprintf(stderr,
                 "msdsynth: simulate: wrote %s: %lld rows, %lld ticks of %d masses; %.2f s\n",
                 o.out.c_str(), static_cast<long long>(rows), static_cast<long long>(o.ticks),
                 model.MassCount(), progress.Seconds());
  return 0;
}

}  // namespace

Runner AddSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Run a scene or msd script and write CSV");
  sub->add_option("scene", o->scene, "Scene file or msd script")->required();
  sub->add_option("--ticks", o->ticks, "Number of steps (at most 1e10)")
      ->required()
      ->transform(Finite(0, 1e10));
  sub->add_option("--every", o->every, "Emit every K ticks")->transform(Finite(1, 1e10));
  sub->add_option("--what", o->what, "pos, speed or force")
      ->check(CLI::IsMember({"pos", "speed", "force"}));
  std::vector<std::string> names;
  for (const auto& [name, kind] : kIntegratorNames) names.emplace_back(name);
  sub->add_option("--integrator", o->integrator, "Integration scheme")->check(CLI::IsMember(names));
  sub->add_option("--substeps", o->substeps, "Substeps per tick")->transform(Finite(1, 1024));
  sub->add_option("--threads", o->threads,
                  "Threads that tick one model (default: the scene's [model] threads, 1)")
      ->check(CLI::Range(1, TickThreads::kMaxThreads));
  sub->add_option("--precision", o->precision, "float or double")
      ->check(CLI::IsMember({"float", "double"}));
  sub->add_option("-o,--output", o->out, "Output CSV (default, or -: standard output)");
  sub->add_option("--rate", o->rate,
                  "tick_rate = \"audio\" scenes: the sample rate to tick at (default 48000)")
      ->transform(Finite(1.0, 192000.0));
  sub->add_flag("--quiet", o->quiet, "No progress line and no summary line (warnings stay)");
  sub->add_flag("--strict", o->strict, "An unstable scene is an error (exit 1, nothing written)");
  sub->add_option("--answers", o->answers,
                  "Write the answers of the script's `get` messages to this CSV");
  return [o] {
    // An msd script, or a scene file's model (its masses, links, walls and included script;
    // its gestures and MIDI belong to render and play).
    const bool isScene = std::filesystem::path(o->scene).extension() == ".toml";
    const double rate = o->rate > 0 ? o->rate : 48000.0;
    const bool isMdl = std::filesystem::path(o->scene).extension() == ".mdl";
    const SceneDef scene = isScene ? LoadSceneFile(o->scene, rate)
                           : isMdl ? SceneFromMdlFile(o->scene, rate)
                                   : SceneFromMsdScript(o->scene);
    if (o->rate > 0 && !scene.clock.Audio())
      throw std::runtime_error("--rate: " + o->scene +
                               " does not tick at the audio rate (tick_rate = \"audio\")");
    RegisterSceneInputs(scene);
    if (o->out == "-") o->out.clear();  // `-o -`: standard output, as in every Unix tool
    const bool useFloat = o->precision.empty() ? !scene.doublePrecision : o->precision == "float";
    return useFloat ? Simulate<float>(*o, scene) : Simulate<double>(*o, scene);
  };
}

}  // namespace msd::app
