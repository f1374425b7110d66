// `msdsynth render PRESET [--midi FILE.mid] [--seconds S] [--rate HZ] -o OUT.wav`
// Ends with one line on standard error: what it wrote, its length, peak and clipped samples,
// and the time taken (app/progress.h); a progress line on a terminal for long renders.
#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/gui/video.h"
#include "app/output_file.h"
#include "app/progress.h"
#include "engine/stability.h"
#include "engine/tick_threads.h"
#include "fileformats/midi_file.h"
#include "fileformats/wav_writer.h"
#include "instruments/play/physics.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "render/default_note.h"
#include "render/offline_render.h"

namespace msd::app {

namespace {

struct RenderOptions {
  std::string preset;
  std::string midi;
  double seconds = 0;  // 0: the scene's default
  double rate = 48000;
  int block = 256;
  int threads = 0;  // 0: the scene's [model] threads
  std::string out;
  std::string trace;
  int traceMass = -1;
  bool floatWav = false;
  std::string video;  // a PNG sequence of the model, in sync with the WAV
  double fps = 25;
  bool demo = false;        // the scene's [[gesture]] list even with --midi
  bool noGestures = false;  // never the scene's [[gesture]] list
  bool strict = false;      // an unstable scene is an error
  bool quiet = false;       // no progress line, no summary line
};

bool NamedFlac(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".flac") == 0;
}

// --strict: the load-time stability check (one line a link group) as errors, before any work.
void RefuseUnstable(const std::shared_ptr<const Scene>& scene, double rate) {
  const SceneDef& def = SceneAtRate(scene, rate)->Def();
  const auto model = BuildSceneModel<double>(def, def.integrator, def.substeps);
  const double tickRate = def.clock.everySamples > 0 ? rate / def.clock.everySamples : def.clock.hz;
  const auto lines = SummariseStability(model, tickRate);
  if (lines.empty()) return;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    std::fprintf(stderr, "%s: error: %s\n", def.file.c_str(), lines[i].c_str());
  throw std::runtime_error(def.file + ": error: " + lines.back() + " (--strict)");
}

// What --seconds of --rate and the level of the sound say in one line, with the time taken.
void PrintWrote(const RenderOptions& o, const render::OfflineRenderResult& r, double seconds) {
  const SoundLevel level = MeasureLevel(r.interleaved);
  const double length = static_cast<double>(r.interleaved.size()) / r.channels / o.rate;
  std::fprintf(stderr,
               "msdsynth: render: wrote %s: %.3f s, %d ch, %g Hz, %s; peak %s, %zu samples %s; "
               "%.2f s\n",
               o.out.c_str(), length, r.channels, o.rate,
               o.floatWav         ? "32-bit float"
               : NamedFlac(o.out) ? "24-bit FLAC"
                                  : "24-bit",
               Dbfs(level.peak).c_str(), level.beyondFullScale,
               o.floatWav ? "beyond full scale (kept)" : "clipped", seconds);
}

// A 24-bit file cannot hold |x| > 1: say so, whatever --quiet says.
void WarnIfClipped(const RenderOptions& o, const render::OfflineRenderResult& r) {
  const SoundLevel level = MeasureLevel(r.interleaved);
  if (level.beyondFullScale == 0) return;
  if (o.floatWav)
    std::fprintf(stderr,
                 "msdsynth: render: note: %s: %zu samples beyond full scale (peak %s), kept as "
                 "they are in the float file\n",
                 o.out.c_str(), level.beyondFullScale, Dbfs(level.peak).c_str());
  else
    std::fprintf(stderr,
                 "msdsynth: render: warning: %s: %zu samples clipped to full scale (peak %s); "
                 "lower the scene's gain or write --float\n",
                 o.out.c_str(), level.beyondFullScale, Dbfs(level.peak).c_str());
}

// OUT.flac: 24-bit FLAC, at most 8 channels; any other name: WAV (WAVE_FORMAT_EXTENSIBLE past
// two channels, fileformats/wav_writer.h).
render::WavFormat OutputFormat(const RenderOptions& o, int channels) {
  render::WavFormat format;
  format.sampleRate = static_cast<int>(o.rate);
  format.channels = channels;
  format.sample = o.floatWav ? render::WavSampleFormat::kFloat32 : render::WavSampleFormat::kPcm24;
  if (NamedFlac(o.out)) format.container = render::SoundContainer::kFlac;
  return format;
}

// What the output's kind cannot hold, said before any work: --float or more than 8 channels
// in a .flac.
void CheckOutputFormat(const RenderOptions& o, int channels) {
  if (!NamedFlac(o.out)) return;
  if (o.floatWav)
    throw std::runtime_error(o.out + ": --float: FLAC holds integer samples only (write a .wav)");
  if (channels > render::kMaxFlacChannels)
    throw std::runtime_error(
        o.out + ": FLAC holds at most " + std::to_string(render::kMaxFlacChannels) +
        " channels, the scene has " + std::to_string(channels) + " (write a .wav)");
}

int Render(const RenderOptions& o) {
  Progress progress("render", o.quiet);
  auto scene = LoadScene(o.preset);
  const SceneDef& def = scene->Def();
  CheckOutputFormat(o, def.channels);
  if (def.clock.External())  // H17: it rendered silence with rc 0 and no word
    throw std::runtime_error(def.file +
                             ": tick_rate = \"external\": the model ticks only on a live bang "
                             "(play, OSC /msd/bang, Pd), and render sends none");
  if (o.strict) RefuseUnstable(scene, o.rate);
  RegisterSceneInputs(def);
  render::RegisterInput(o.midi);
  render::OfflineRenderOptions ro;
  ro.seconds = o.seconds > 0 ? o.seconds : def.defaultSeconds;
  ro.sampleRate = o.rate;
  ro.blockFrames = o.block;
  const std::string midi = !o.midi.empty() ? o.midi : def.demoMidi;
  if (!midi.empty()) ro.midi = render::ReadMidiFile(midi);
  if (midi.empty()) ro.midi = render::DefaultNote(def);  // a .mdl model: one note at 0.05 s
  // The scene's gestures are its demo: played when no MIDI is given, or with --demo.
  ro.gestures = !o.noGestures && (o.midi.empty() || o.demo);
  ro.progress = [&progress](double fraction) { progress.Update(fraction); };

  std::unique_ptr<OutputFile> trace;
  if (!o.trace.empty()) {
    // A mass that is not there would be traced as zeros.
    if (BuildSceneModel<double>(def, def.integrator, def.substeps).MassIndexOfId(o.traceMass) < 0)
      throw std::runtime_error("--trace-mass: no mass has creation number " +
                               std::to_string(o.traceMass) + " in " + def.file);
    // One row a tick: the traced mass's position and speed on every axis (fig. 5.4, bottom).
    trace = std::make_unique<OutputFile>(o.trace);
    std::fprintf(trace->get(), "tick,seconds");
    for (int a = 1; a <= def.dims; ++a) std::fprintf(trace->get(), ",x%d", a);
    for (int a = 1; a <= def.dims; ++a) std::fprintf(trace->get(), ",v%d", a);
    std::fputc('\n', trace->get());
    auto tick = std::make_shared<long long>(0);
    const double tickRate = def.clock.Audio()            ? o.rate  // a tick per sample
                            : def.clock.everySamples > 0 ? o.rate / def.clock.everySamples
                                                         : def.clock.hz;
    ro.tickObserver = [&, tick, tickRate](const ScenePlayer& p) {
      std::fprintf(trace->get(), "%lld,%.6f", *tick, static_cast<double>(*tick) / tickRate);
      for (int a = 0; a < p.Dims(); ++a)
        std::fprintf(trace->get(), ",%.9g", p.MassValue(o.traceMass, a, 0));
      for (int a = 0; a < p.Dims(); ++a)
        std::fprintf(trace->get(), ",%.9g", p.MassValue(o.traceMass, a, 1));
      std::fputc('\n', trace->get());
      ++*tick;
    };
  }

  std::unique_ptr<gui::VideoWriter> video;
  if (!o.video.empty()) {
    video = std::make_unique<gui::VideoWriter>(gui::VideoOptions{o.video, o.fps});
    video->SetSeconds(ro.seconds);
    ro.tickObserver = video->Observer(std::move(ro.tickObserver));
  }

  const auto result = render::RenderOffline(scene, ro);
  progress.Clear();
  for (const auto& w : result.warnings)
    std::fprintf(stderr, "%s: warning: %s\n", def.file.c_str(), w.c_str());
  if (result.counters.guardEvents > 0)
    std::fprintf(stderr, "%s: warning: the guard reset %llu diverged masses\n", def.file.c_str(),
                 static_cast<unsigned long long>(result.counters.guardEvents));
  render::WriteWav(o.out, OutputFormat(o, result.channels), result.interleaved);
  if (trace) trace->Commit();
  if (video) video->Keep();
  if (video && !o.quiet)
    std::fprintf(stderr, "msdsynth: render: %d frames at %g fps in %s\n", video->FramesWritten(),
                 o.fps, o.video.c_str());
  WarnIfClipped(o, result);
  if (!o.quiet) PrintWrote(o, result, progress.Seconds());
  return 0;
}

}  // namespace

Runner AddRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render a preset or scene offline to WAV");
  sub->add_option("preset", o->preset, PresetHelp("a .toml/.msd file"))->required();
  sub->add_option("--midi", o->midi, "Standard MIDI file (default: the preset's demo)")
      ->check(CLI::ExistingFile);
  sub->add_option("--seconds", o->seconds, "Length (default: the preset's)")
      ->transform(Finite(0.001, 3600.0));
  sub->add_option("--rate", o->rate, "Sample rate in Hz")->transform(Finite(22050.0, 192000.0));
  sub->add_option("--block", o->block, "Callback block size in frames")->transform(Finite(1, 8192));
  sub->add_option("--trace", o->trace, "Write a CSV of one mass per tick (with --trace-mass)");
  sub->add_option("--trace-mass", o->traceMass, "Creation number of the traced mass");
  sub->add_flag("--float", o->floatWav, "Write 32-bit float WAV (default 24-bit PCM)");
  sub->add_option("-o,--output", o->out, "Output WAV (OUT.flac: 24-bit FLAC, up to 8 channels)")
      ->required();
  sub->add_option("--video", o->video, "Also write the model's animation here as PNG frames");
  sub->add_option("--fps", o->fps, "Frames per second of --video")->transform(Finite(1.0, 240.0));
  sub->add_flag("--demo", o->demo, "Play the scene's [[gesture]] demo even with --midi");
  sub->add_flag("--no-gestures", o->noGestures, "Never play the scene's [[gesture]] demo");
  sub->add_flag("--strict", o->strict, "An unstable scene is an error (exit 1, nothing written)");
  sub->add_flag("--quiet", o->quiet, "No progress line and no summary line (warnings stay)");
  sub->add_option("--threads", o->threads,
                  "Threads that tick one model (default: the scene's [model] threads, 1)")
      ->check(CLI::Range(1, TickThreads::kMaxThreads));
  return [o] {
    if (!o->trace.empty() && o->traceMass < 0)
      throw std::runtime_error("render: --trace needs --trace-mass ID");
    SetThreadsOverride(o->threads);
    return Render(*o);
  };
}

}  // namespace msd::app
