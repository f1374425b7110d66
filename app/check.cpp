// `msdsynth check DIR [--update] [--update-all] [--junit OUT.xml] [--diff-dir D] [--jobs N]`:
// renders every case STEM.check.toml of DIR and compares it with its golden STEM.golden.flac
// (docs/regression.md). One line a case on stdout; on a terminal, a progress line on stderr.
// Exit 0: every case is the same (or was updated); 1: a case differs; 2: a case errs.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "app/commands.h"
#include "app/junit_report.h"
#include "app/output_file.h"
#include "app/progress.h"
#include "fileformats/compare_png.h"
#include "fileformats/sound_compare.h"
#include "fileformats/wav_reader.h"
#include "fileformats/wav_writer.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "render/check_case.h"

namespace msd::app {

namespace fs = std::filesystem;

namespace {

struct CheckOptions {
  std::string dir, junit, diffDir;
  bool update = false, updateAll = false;
  bool quiet = false;  // no progress line
  int jobs = 1;
};

enum class Outcome { kSame, kDiffers, kError, kUpdated };

struct CaseResult {
  std::string file, stem;
  Outcome outcome = Outcome::kError;
  std::string line;     // what the case's line says after "STEM: "
  std::string details;  // more for the JUnit failure
  double seconds = 0;
};

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<std::string> FindCases(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory of cases");
  std::vector<std::string> cases;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > 11 &&
        name.compare(name.size() - 11, 11, ".check.toml") == 0)
      cases.push_back(entry.path().string());
  }
  if (ec) throw std::runtime_error(dir + ": cannot list: " + ec.message());
  if (cases.empty()) throw std::runtime_error(dir + ": no cases (STEM.check.toml files)");
  std::sort(cases.begin(), cases.end());
  return cases;
}

std::string GoldenName(const std::string& golden) {
  return fs::path(golden).filename().string();
}

// The comparison's line, with the length mismatch after it.
std::string Describe(const render::SoundComparison& cmp) {
  std::string line = cmp.Line();
  if (cmp.lengthsDiffer)
    line += "; lengths differ: golden " + std::to_string(cmp.referenceFrames) + " frames, render " +
            std::to_string(cmp.candidateFrames);
  return line;
}

CaseResult RunCase(const std::string& file, const CheckOptions& o) {
  const Clock::time_point t0 = Clock::now();
  CaseResult r;
  r.file = file;
  r.stem = fs::path(file).filename().string();
  r.stem.resize(r.stem.size() - 11);
  try {
    const render::CheckCase c = render::LoadCheckCase(file);
    const render::WavData now = render::RenderCheckCase(c);
    const std::string golden = render::GoldenPath(c, now.channels);  // .wav past 8 channels
    std::string before;                                              // why the golden is rewritten
    if (o.updateAll) {
      before = "rewritten";
    } else if (!fs::exists(golden)) {
      if (!o.update) throw std::runtime_error(golden + ": no golden (write one with --update)");
      before = "it had none";
    } else {
      render::SoundComparison cmp;
      try {
        cmp = render::CompareSounds(render::ReadWav(golden), now, c.compare);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(golden + ": cannot compare with the render: " + e.what());
      }
      r.line = Describe(cmp);
      if (cmp.same) {
        r.outcome = Outcome::kSame;
        r.seconds = Since(t0);
        return r;
      }
      if (!o.diffDir.empty())
        render::WriteComparisonPng((fs::path(o.diffDir) / (r.stem + ".diff.png")).string(), cmp);
      if (!o.update) {
        r.outcome = Outcome::kDiffers;
        r.details = r.line + "\ngolden " + golden + ", case " + file;
        r.seconds = Since(t0);
        return r;
      }
      before = "it " + r.line;
    }
    render::WriteGolden(golden, now);
    r.outcome = Outcome::kUpdated;
    r.line = "updated " + GoldenName(golden) + " (" + before + ")";
  } catch (const std::exception& e) {
    r.outcome = Outcome::kError;
    r.line = std::string("error: ") + e.what();
  }
  r.seconds = Since(t0);
  return r;
}

// Every file the cases read is an input: the case files, their scenes and MIDI, and their
// goldens unless they are to be rewritten. No output (--junit, a diff picture) may be one.
void RegisterCaseInputs(const std::vector<std::string>& files, const CheckOptions& o) {
  for (const std::string& file : files) {
    render::RegisterInput(file);
    try {
      const render::CheckCase c = render::LoadCheckCase(file);
      render::RegisterInput(c.scene);
      render::RegisterInput(c.midi);
      // What the scene reads too: its script, tables, meshes and sources (H10).
      RegisterSceneInputs(LoadScene(c.scene)->Def());
      if (!o.update && !o.updateAll) {
        render::RegisterInput(c.golden);
        render::RegisterInput(render::GoldenPath(c, render::kMaxFlacChannels + 1));
      }
    } catch (const std::exception&) {
      // a malformed case is reported as its own error line by RunCase
    }
  }
  CheckOutputs({o.junit});
}

int Check(const CheckOptions& o) {
  const Clock::time_point t0 = Clock::now();
  const std::vector<std::string> files = FindCases(o.dir);
  RegisterCaseInputs(files, o);
  if (!o.diffDir.empty()) {
    std::error_code ec;
    fs::create_directories(o.diffDir, ec);
    if (ec) throw std::runtime_error(o.diffDir + ": cannot create: " + ec.message());
  }
  std::vector<CaseResult> results(files.size());
  std::vector<bool> done(files.size(), false);
  std::size_t printed = 0, finished = 0;
  Progress progress("check", o.quiet);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < files.size();) {
      CaseResult r = RunCase(files[i], o);
      std::lock_guard<std::mutex> lock(mutex);
      results[i] = std::move(r);
      done[i] = true;
      ++finished;
      // The lines come out in the cases' order, whatever order the jobs finish in.
      progress.Clear();  // before the case's line, drawn again after it
      for (; printed < files.size() && done[printed]; ++printed)
        std::printf("%s: %s\n", results[printed].stem.c_str(), results[printed].line.c_str());
      std::fflush(stdout);
      if (finished < files.size())
        progress.Update(static_cast<double>(finished) / static_cast<double>(files.size()),
                        std::to_string(finished) + "/" + std::to_string(files.size()) + " cases");
    }
  };
  const int jobs = std::clamp(o.jobs, 1, static_cast<int>(files.size()));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  progress.Clear();

  int same = 0, differ = 0, errors = 0, updated = 0;
  std::vector<JunitCase> junit;
  for (const CaseResult& r : results) {
    same += r.outcome == Outcome::kSame;
    differ += r.outcome == Outcome::kDiffers;
    errors += r.outcome == Outcome::kError;
    updated += r.outcome == Outcome::kUpdated;
    JunitCase j{r.stem, r.file, r.seconds, JunitCase::Status::kPassed, r.line, r.details};
    if (r.outcome == Outcome::kDiffers) j.status = JunitCase::Status::kFailed;
    if (r.outcome == Outcome::kError) j.status = JunitCase::Status::kError;
    junit.push_back(std::move(j));
  }
  std::printf("check: %zu cases: %d same, %d differ, %d errors, %d updated (%.1f s)\n",
              files.size(), same, differ, errors, updated, Since(t0));
  if (!o.junit.empty()) {
    WriteJunitXml(o.junit, o.dir, junit);
    std::fprintf(stderr, "msdsynth: check: wrote %s: %zu cases\n", o.junit.c_str(), junit.size());
  }
  return errors > 0 ? 2 : differ > 0 ? 1 : 0;
}

}  // namespace

Runner AddCheckCommand(CLI::App& app) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "Render a folder of cases (STEM.check.toml) and compare them with their goldens");
  sub->add_option("dir", o->dir, "The folder of cases")->required();
  sub->add_flag("--update", o->update, "Write the goldens of the cases that differ or lack one");
  sub->add_flag("--update-all", o->updateAll, "Rewrite every golden");
  sub->add_option("--junit", o->junit, "Write a JUnit XML report here");
  sub->add_option("--diff-dir", o->diffDir, "Write each failing case's STEM.diff.png here");
  sub->add_option("--jobs", o->jobs, "Cases rendered at once")->transform(Finite(1, 256));
  sub->add_flag("--quiet", o->quiet, "No progress line");
  return [o] {
    try {
      return Check(*o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
  };
}

}  // namespace msd::app
