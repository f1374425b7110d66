// The second hostile run (issue 28) at the scene door: what a load makes is bounded before it
// is made (H04), and the rules of docs/reliability.md hold for scenes and live edits.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <string>
#include <thread>

#include "engine/force_table.h"
#include "fileformats/mesh_file.h"
#include "fileformats/midi_file.h"
#include "fileformats/spectrogram.h"
#include "fileformats/wav_reader.h"
#include "fileformats/wav_writer.h"
#include "instruments/play/scene_edit.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"
#include "synth/io/sound_file.h"

namespace msd {
namespace {

std::string HostileLoadError(const std::string& text) {
  try {
    LoadSceneText(text, "hostile.toml");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

std::string PolyChain(int polyphony, int count, bool retune = true) {
  return "[scene]\npolyphony = " + std::to_string(polyphony) +
         "\n[model]\ndims = 1\ntick_rate = \"audio\"\n[[generate]]\ntype = \"chain\"\ncount = " +
         std::to_string(count) +
         "\nfixed_ends = true\nlink = { stiffness = 0.1, damping = 0.001 }\n"
         "[[note]]\ntype = \"pluck\"\nmass = 3\naxis = \"x\"\namount = 0.3\nretune = " +
         (retune ? "true" : "false") + "\n[[listen]]\nmass = 5\naxis = \"x\"\n";
}

// H04: a 300-byte scene of 256 copies of a 1,000,000-mass chain took 15 GB (the 1 GiB check
// counted one copy) and asked the dense modal analysis for an n x n eigenproblem (8 TB).
TEST(HostileSecond, PolyphonyCopiesAndTheModalAnalysisAreCountedAtLoad) {
  // Refused before the chain is made.
  std::string e = HostileLoadError(PolyChain(256, 1000000));
  EXPECT_NE(e.find("generate[0].count: needs more than 1 GiB for 1000000 masses and 999999 "
                   "links in 1-D (the scene and its 256 copies of [scene] polyphony)"),
            std::string::npos)
      << e;
  e = HostileLoadError(PolyChain(256, 30000));
  EXPECT_NE(e.find("(the scene and its 256 copies of [scene] polyphony)"), std::string::npos) << e;
  // Within 1 GiB but beyond the dense analysis: refused, naming the way out.
  e = HostileLoadError(PolyChain(4, 3000));
  EXPECT_NE(e.find("scene.polyphony: retuning analyses the modes of 2998 degrees of freedom "
                   "(mobile masses x dims); at most 1024"),
            std::string::npos)
      << e;
  EXPECT_EQ(HostileLoadError(PolyChain(4, 3000, false)), "");
  EXPECT_EQ(HostileLoadError(PolyChain(4, 1000)), "");
}

namespace fs = std::filesystem;

// Runs fn on a thread; a hang (a FIFO that blocks the load) ends the test binary with a
// failure line instead of waiting for ctest's timeout.
void FinishesWithin(std::chrono::seconds limit, const std::string& what, std::function<void()> fn) {
  std::packaged_task<void()> task(std::move(fn));
  auto done = task.get_future();
  std::thread(std::move(task)).detach();
  if (done.wait_for(limit) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: %s did not finish within %lld s\n", what.c_str(),
                 static_cast<long long>(limit.count()));
    std::_Exit(1);
  }
  done.get();
}

// What fn throws, or "" when it throws nothing; within 20 s.
std::string Refusal(const std::string& what, const std::function<void()>& fn) {
  std::string e;
  FinishesWithin(std::chrono::seconds(20), what, [&] {
    try {
      fn();
    } catch (const std::exception& x) {
      e = x.what();
    }
  });
  return e;
}

fs::path Dir() {
  const fs::path d = fs::temp_directory_path() / ("msd-hostile2-" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}

fs::path Fifo(const std::string& name) {
  const fs::path p = Dir() / name;
  fs::remove(p);
  EXPECT_EQ(mkfifo(p.c_str(), 0600), 0);
  return p;
}

// H06, H07: a table, mesh, scene, script, MIDI, WAV or sound source that is a FIFO blocked the
// load (over OSC the control thread); /dev/zero as a table took 3-8 GB. Each is refused by
// name, at once.
TEST(HostileSecond, InputsThatAreNotRegularFilesAreRefusedByName) {
  const std::string fifo = "is a FIFO, not a regular file";
  std::string e = Refusal("table /dev/zero", [] { ForceTable::Load("/dev/zero"); });
  EXPECT_EQ(e, "/dev/zero: force table is a device, not a regular file");
  const fs::path table = Fifo("t.txt");
  e = Refusal("FIFO table", [&] { ForceTable::Load(table.string()); });
  EXPECT_EQ(e, table.string() + ": force table " + fifo);
  e = Refusal("directory table", [&] { ForceTable::Load(Dir().string()); });
  EXPECT_EQ(e, Dir().string() + ": force table is a directory, not a file");
  const fs::path mesh = Fifo("m.off");
  e = Refusal("FIFO mesh", [&] { meshfile::ReadMeshFile(mesh.string()); });
  EXPECT_EQ(e, mesh.string() + ":0: file: " + fifo);
  const fs::path scene = Fifo("s.toml");
  e = Refusal("FIFO scene", [&] { LoadSceneFile(scene.string()); });
  EXPECT_EQ(e, scene.string() + ":0: file: " + fifo);
  const fs::path script = Fifo("s.msd");
  e = Refusal("FIFO script", [&] { LoadMsdScript(script.string()); });
  EXPECT_EQ(e, script.string() + ":0: file: " + fifo);
  const fs::path midi = Fifo("s.mid");
  e = Refusal("FIFO MIDI", [&] { render::ReadMidiFile(midi.string()); });
  EXPECT_NE(e.find("MIDI file " + fifo), std::string::npos) << e;
  const fs::path wav = Fifo("g.wav");
  e = Refusal("FIFO WAV", [&] { render::ReadWav(wav.string()); });
  EXPECT_NE(e.find(fifo), std::string::npos) << e;
  e = Refusal("FIFO source",
              [&] { synth::LoadSoundFile(wav, 48000.0f, synth::ResampleQuality::kMedium); });
  EXPECT_NE(e.find(fifo), std::string::npos) << e;
  e = Refusal("/dev/zero source", [&] {
    synth::LoadSoundFile("/dev/zero", 48000.0f, synth::ResampleQuality::kMedium);
  });
  EXPECT_NE(e.find("is a device, not a regular file"), std::string::npos) << e;
  // A scene naming a FIFO mesh is refused with the scene's line.
  e = Refusal("scene with a FIFO mesh", [&] {
    LoadSceneText(
        "[model]\ndims = 3\n[[generate]]\ntype = \"mesh\"\nfile = \"" + mesh.string() + "\"\n",
        "hostile.toml");
  });
  EXPECT_NE(e.find(fifo), std::string::npos) << e;
  fs::remove_all(Dir());
}

// H18: table lines that are not two numbers ("l.5 7", "nan 1", "hello world") were skipped
// without a word. Each is refused with its line; a blank or comment line is still skipped.
TEST(HostileSecond, TableLinesThatAreNotPointsAreRefused) {
  const fs::path p = Dir() / "t.txt";
  for (const char* bad : {"l.5 7", "nan 1", "hello world", "1", "1 2 3"}) {
    std::ofstream(p) << "# elongation force\n0 0\n\n" << bad << "\n2 1\n";
    const std::string e = Refusal("table", [&] { ForceTable::Load(p.string()); });
    EXPECT_EQ(e, p.string() + ":4: expected two finite numbers 'elongation force'") << bad;
  }
  std::ofstream(p) << "# elongation force\n0 0\n   \n1 1 # a comment\n";
  EXPECT_EQ(ForceTable::Load(p.string()).Elongations().size(), 2u);
  fs::remove_all(Dir());
}

// H17: ticks_every beside tick_rate = "audio" was ignored.
TEST(HostileSecond, TicksEveryWithAnAudioOrExternalClockIsRefused) {
  EXPECT_NE(
      HostileLoadError("[model]\ntick_rate = \"audio\"\nticks_every = 4\n")
          .find("hostile.toml:3: model.ticks_every: has no meaning with tick_rate = \"audio\""),
      std::string::npos);
  EXPECT_NE(
      HostileLoadError("[model]\ntick_rate = \"external\"\nticks_every = 4\n").find("external"),
      std::string::npos);
  EXPECT_EQ(HostileLoadError("[model]\ntick_rate = 200\nticks_every = 4\n"), "");
}

// H19: a scene's `name = ""` was taken, and could never be named again.
TEST(HostileSecond, SceneNamesAreWordsThatAreNotNumbers) {
  const std::string head = "[model]\ndims = 1\n[[mass]]\nposition = [0]\nname = ";
  EXPECT_NE(HostileLoadError(head + "\"\"\n").find("hostile.toml:5: mass[0].name: '' is empty"),
            std::string::npos)
      << HostileLoadError(head + "\"\"\n");
  EXPECT_NE(HostileLoadError(head + "\"7\"\n").find("is a number"), std::string::npos);
  EXPECT_NE(HostileLoadError(head + "\"a b\"\n").find("one word"), std::string::npos);
  EXPECT_EQ(HostileLoadError(head + "\"a\"\n"), "");
  EXPECT_EQ(HostileLoadError("[model]\ndims = 1\n[[mass]]\nposition = [0]\n"), "");
}

// H14: an 80-byte scene, a 32-D flock of 100,000 birds: one tick ran for minutes (the search
// compares about every pair above 3-D). H21: a box of +-1e308 was refused as "rest_length ...
// got inf", a key never written.
TEST(HostileSecond, AFlocksSearchIsBoundedAtLoad) {
  const std::string flock = "[model]\ndims = 32\n[[generate]]\ntype = \"flock\"\ncount = ";
  std::string e = HostileLoadError(flock + "100000\n");
  EXPECT_NE(e.find("hostile.toml:5: generate[0].count: 100000 birds in 32-D: the neighbour "
                   "search compares"),
            std::string::npos)
      << e;
  EXPECT_EQ(HostileLoadError(flock + "2000\n"), "");
  EXPECT_EQ(HostileLoadError("[model]\ndims = 2\n[[generate]]\ntype = \"flock\"\ncount = 10000\n"),
            "");
  e = HostileLoadError(
      "[model]\ndims = 2\n[[generate]]\ntype = \"flock\"\nbox_min = [-1e308, -1e308]\n"
      "box_max = [1e308, 1e308]\n");
  EXPECT_NE(e.find("box_max: the box is too large"), std::string::npos) << e;
}

// H13: `compare --fft 65536 --hop 2` on 2 s asked for 12 GB: frames x bins is bounded.
TEST(HostileSecond, ASpectrogramsCellsAreBoundedBeforeAllocating) {
  const std::vector<float> two(96000, 0.0f);
  render::SpectrogramOptions o;
  o.fftSize = 65536;
  o.hop = 2;
  try {
    render::ComputeSpectrogram(two, 48000, o);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("48001 frames x 32769 bins"), std::string::npos)
        << e.what();
  }
  o.fftSize = 2048;
  o.hop = 512;
  EXPECT_EQ(render::ComputeSpectrogram(two, 48000, o).frames(), 188);
}

// H22: accepted silently: a Delaunay box_min above box_max, .obj corners 1/2/3/4 and 3/, a
// series link with a direction, min_length above max_length, a WAV named .flac.
TEST(HostileSecond, WhatWasAcceptedSilentlyIsRefused) {
  std::string e = HostileLoadError(
      "[model]\ndims = 2\n[[generate]]\ntype = \"delaunay\"\ncount = 10\nbox_min = [1, 1]\n"
      "box_max = [-1, -1]\n");
  EXPECT_NE(e.find("box_max: must be at least box_min"), std::string::npos) << e;
  const std::string two =
      "[model]\ndims = 2\n[[mass]]\nname = \"a\"\nposition = [0, 0]\n"
      "[[mass]]\nname = \"b\"\nposition = [1, 0]\n[[link]]\nmass1 = \"a\"\n"
      "mass2 = \"b\"\n";
  e = HostileLoadError(two + "kind = \"series\"\ndirection = [1, 0]\n");
  EXPECT_NE(e.find("direction: needs kind = \"tangential\" or \"normal\""), std::string::npos) << e;
  e = HostileLoadError(two + "min_length = 2\nmax_length = 1\n");
  EXPECT_NE(e.find("max_length: min_length 2.000000 is above max_length 1.000000"),
            std::string::npos)
      << e;
  EXPECT_EQ(HostileLoadError(two + "min_length = 1\nmax_length = 2\n"), "");
  const fs::path obj = Dir() / "m.obj";
  for (const char* corner : {"1/2/3/4", "3/", "1/x"}) {
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " << corner << "\n";
    e = Refusal("obj", [&] { meshfile::ReadMeshFile(obj.string()); });
    EXPECT_NE(e.find("is not v, v/vt, v//vn or v/vt/vn"), std::string::npos) << corner << ": " << e;
  }
  for (const char* corner : {"3", "3/1", "3//1", "3/1/1", "-1"}) {
    std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " << corner << "\n";
    EXPECT_EQ(Refusal("obj", [&] { meshfile::ReadMeshFile(obj.string()); }), "") << corner;
  }
  const fs::path wav = Dir() / "g.wav", flac = Dir() / "g.golden.flac";
  const std::vector<float> silence(200, 0.0f);
  render::WriteWav(wav.string(), render::WavFormat{}, silence);
  fs::rename(wav, flac);
  e = Refusal("wav named flac", [&] { render::ReadWav(flac.string()); });
  EXPECT_NE(e.find("named .flac but not a FLAC file"), std::string::npos) << e;
  fs::remove_all(Dir());
}

// H15: `edit deleteMass 30` into `play string --record` gave a -89.9 sample: the mic kept
// reading a deleted mass (0 - rest). It falls silent smoothly from what it last heard.
TEST(HostileLive, AMicOnADeletedMassFallsSilentSmoothly) {
  const std::string scene =
      "[model]\ndims = 1\ntick_rate = \"audio\"\n[[mass]]\nposition = [0]\nmobile = false\n"
      "[[mass]]\nposition = [30]\n[[link]]\nmass1 = 0\nmass2 = 1\nstiffness = 0.01\n"
      "damping = 0.0001\n[[listen]]\nmass = 1\naxis = \"x\"\n";
  ScenePlayer p(std::make_shared<Scene>(LoadSceneText(scene, "mic.toml")), 48000, 64);
  std::vector<float> out(64 * static_cast<std::size_t>(p.Channels()));
  p.Apply(SceneCommand::Edit{p.PrepareEdit("forceX 1 0.5")});
  double before = 0;
  for (int b = 0; b < 20; ++b) {
    p.Process({}, out, 64);
    for (float s : out) before = std::max(before, static_cast<double>(std::abs(s)));
  }
  ASSERT_GT(before, 0.1);
  const double last = out.back();
  p.Apply(SceneCommand::Edit{p.PrepareEdit("deleteMass 1")});
  double after = 0, step = 0, prev = last, end = 0;
  for (int b = 0; b < 75; ++b) {  // 100 ms
    p.Process({}, out, 64);
    for (float s : out) {
      after = std::max(after, static_cast<double>(std::abs(s)));
      step = std::max(step, std::abs(s - prev));
      prev = s;
    }
    end = std::abs(out.back());
  }
  EXPECT_LE(after, before * 1.01);  // was 30: the step to 0 - rest
  EXPECT_LT(step, 0.01 * before + 0.005);
  EXPECT_LT(end, 1e-6);
}

// H15: a live `setD 3 -5`, which load warns about, was taken with no word (samples to 3e9).
// It is refused with the loader's words.
TEST(HostileLive, AnEditTheLoaderWouldWarnAboutIsRefusedWithItsWords) {
  ScenePlayer p(LoadScene(std::string(MSD_SOURCE_DIR) + "/presets/examples/string.msd"), 48000, 64);
  std::string e;
  try {
    delete p.PrepareEdit("setD 3 -5");
  } catch (const ScriptError& x) {
    e = x.what();
  }
  EXPECT_EQ(e.rfind("edit: refused: ", 0), 0u) << e;  // then the loader's warning
  EXPECT_NE(e.find("unstable"), std::string::npos) << e;
  EXPECT_NE(e.find("sum(K)/M + 2 sum(D)/M"), std::string::npos) << e;
  // A stable edit of the same link is taken.
  p.Apply(SceneCommand::Edit{p.PrepareEdit("setD 3 0.001")});
  std::vector<float> out(64 * static_cast<std::size_t>(p.Channels()));
  p.Process({}, out, 64);
  for (float s : out) EXPECT_TRUE(std::isfinite(s));
}

std::string Text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// H11: the editor's Save replaced a device with a regular file, overwrote its own input scene,
// and `--save out.toml` rewrote out.model.msd when that was the scene's included script.
TEST(HostileSecond, TheEditorsSaveNeverReplacesADeviceOrAnInput) {
  const fs::path dir = Dir();
  const std::string script =
      "dims 2\nmass a mobile 1 0 0\nmass b fixed 1 1 0\nlink l a b 1 0\n"
      "at 10 forceX a 1\n";
  std::ofstream(dir / "out.model.msd") << script;
  const std::string scene = "# my comment\n[model]\nscript = \"out.model.msd\"\n";
  std::ofstream(dir / "out.toml") << scene;
  const SceneDef def = LoadSceneFile((dir / "out.toml").string());
  const Model<double> model = BuildSceneModel<double>(def, def.integrator, def.substeps);
  auto save = [&](const fs::path& to, bool over) {
    try {
      SaveEditedScene(def, model, to.string(), over);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = save("/dev/null", false);
  EXPECT_EQ(e, "/dev/null: is a device, not a regular file: the editor saves to a regular file");
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_NE(save(dir, false).find("is a directory"), std::string::npos);
  e = save(dir / "out.toml", false);
  EXPECT_NE(e.find("is the scene's own file; save elsewhere, or give --save-over"),
            std::string::npos)
      << e;
  EXPECT_EQ(Text(dir / "out.toml"), scene);
  // Elsewhere, but its model script would be the scene's own included script.
  std::ofstream(dir / "other.toml") << scene;
  const SceneDef other = LoadSceneFile((dir / "other.toml").string());
  try {
    SaveEditedScene(other, model, (dir / "out.toml").string(), false);
  } catch (const std::exception&) {
  }
  EXPECT_EQ(Text(dir / "out.model.msd"), script);
  EXPECT_EQ(Text(dir / "out.toml"), scene);
  // With --save-over, the scene's own file is replaced (its comment kept).
  EXPECT_EQ(save(dir / "out.toml", true), "");
  EXPECT_NE(Text(dir / "out.toml").find("# my comment"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace msd
