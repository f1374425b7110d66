// What a new user meets first (issue 30): one preset list, a grid's plain-number spacing,
// clipping said out loud, a line for every file written, gestures only as a demo, one
// stability line a link group. Each test fails on the program before it (b099232).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "fileformats/wav_reader.h"
#include "tests/cli/cli_util.h"

namespace msd::cli::test {
namespace {

namespace fs = std::filesystem;

// presets/NAME/NAME.toml: every bundled preset, with its file's description.
std::map<std::string, std::string> PresetFolders() {
  std::map<std::string, std::string> out;
  const std::regex description(R"re(^description = "(.*)"$)re");
  for (const auto& e : fs::directory_iterator(MSD_PRESETS)) {
    const fs::path file = e.path() / (e.path().filename().string() + ".toml");
    if (!fs::exists(file)) continue;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_match(line, m, description)) {
        out[e.path().filename().string()] = m[1];
        break;
      }
    }
  }
  return out;
}

int CountOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// --- 6: one preset list ---------------------------------------------------------------------

TEST(NewUserPresets, PresetsListsEveryFolderWithItsDescription) {
  ScratchDir dir;
  const auto folders = PresetFolders();
  ASSERT_GE(folders.size(), 10u);
  const Result r = RunMsdsynth(dir, "presets");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Lines(r.out), static_cast<int>(folders.size())) << r.out;
  std::istringstream lines(r.out);
  std::set<std::string> listed;
  for (std::string line; std::getline(lines, line);) {
    const std::string name = line.substr(0, line.find(' '));
    ASSERT_TRUE(folders.count(name)) << "not a preset folder: " << line;
    EXPECT_NE(line.find(folders.at(name)), std::string::npos) << "its file's description: " << line;
    listed.insert(name);
  }
  EXPECT_EQ(listed.size(), folders.size());
}

TEST(NewUserPresets, EveryHelpAndTheUnknownNameErrorNameEveryPreset) {
  ScratchDir dir;
  const Result render = RunMsdsynth(dir, "render --help");
  const Result play = RunMsdsynth(dir, "play --help");
  const Result unknown = RunMsdsynth(dir, "render nosuch -o " + dir.Path("x.wav"));
  EXPECT_NE(unknown.status, 0);
  EXPECT_EQ(unknown.err.find(":0:"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("nosuch"), std::string::npos) << unknown.err;
  EXPECT_EQ(Lines(unknown.err), 1) << unknown.err;
  for (const auto& [name, description] : PresetFolders()) {
    EXPECT_NE(render.out.find(name), std::string::npos) << "render --help lacks " << name;
    EXPECT_NE(play.out.find(name), std::string::npos) << "play --help lacks " << name;
    EXPECT_NE(unknown.err.find(name), std::string::npos) << "the error lacks " << name;
  }
  EXPECT_FALSE(fs::exists(dir.Path("x.wav")));
}

// The README's table of bundled instruments names the presets `msdsynth presets` lists, and its
// first screen has the one line for a built clone.
TEST(NewUserPresets, TheReadmeNamesTheSamePresetsAndTheBuiltCloneLine) {
  ScratchDir dir;
  const std::string readme = ReadFile(std::string(MSD_PRESETS) + "/../README.md");
  std::set<std::string> inReadme, listed;
  const std::regex row(R"(\n\| `([a-z0-9]+)` \| )");
  const std::string table = readme.substr(readme.find("## The bundled instruments"));
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row);
       it != std::sregex_iterator(); ++it)
    inReadme.insert((*it)[1]);
  for (const auto& [name, description] : PresetFolders()) listed.insert(name);
  EXPECT_EQ(inReadme, listed);
  const std::string firstScreen = readme.substr(0, readme.find("## Commands"));
  EXPECT_NE(firstScreen.find("\nbuild/msdsynth render additive -o additive.wav\n"),
            std::string::npos);
}

TEST(NewUserPresets, VersionPrintsTheProjectsVersion) {
  ScratchDir dir;
  const Result r = RunMsdsynth(dir, "--version");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "msdsynth " MSD_VERSION "\n");
}

// --- 5: a grid's plain-number spacing -------------------------------------------------------

TEST(NewUserGrid, APlainSpacingAppliesToEveryAxis) {
  ScratchDir dir;
  const std::string scene = dir.Write("grid.toml", R"([model]
dims = 2
[[generate]]
type = "grid"
name = "g"
rows = 3
cols = 2
spacing = 1.5
)");
  const Result r = RunMsdsynth(dir, "simulate " + scene + " --ticks 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const Csv csv = ParseCsv(r.out);
  ASSERT_EQ(csv.rows.size(), 6u);
  // Mass r * cols + c sits at (1.5 c, 1.5 r).
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(std::stod(csv.rows[i][3]), 1.5 * (i % 2)) << "mass " << i;
    EXPECT_DOUBLE_EQ(std::stod(csv.rows[i][4]), 1.5 * (i / 2)) << "mass " << i;
  }
}

// --- 3 and 4: clipping, and the line that ends a command that writes a file ---------------

// The bundled sine preset, 20 times louder (peak about +8 dBFS): its demo notes go far past full
// scale.
std::string LoudSine(const ScratchDir& dir) {
  std::ifstream in(std::string(MSD_PRESETS) + "/sine/sine.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text = std::regex_replace(text, std::regex("gain = 0.5"), "gain = 10");
  text = std::regex_replace(text, std::regex(R"(\.\./scale13/)"),
                            std::string(MSD_PRESETS) + "/scale13/");
  return dir.Write("loud.toml", text);
}

TEST(NewUserClipping, A24BitRenderThatClipsSaysHowManyAndThePeak) {
  ScratchDir dir;
  const std::string wav = dir.Path("loud.wav");
  const Result r = RunMsdsynth(dir, "render " + LoudSine(dir) + " --seconds 1 -o " + wav);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::regex clipped(
      R"(warning: .*loud\.wav: ([0-9]+) samples clipped .*peak \+([0-9.]+) dBFS)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, clipped)) << r.err;
  // The count and the peak are the float render's: the same render written as float holds them.
  const Result f = RunMsdsynth(
      dir, "render " + LoudSine(dir) + " --seconds 1 --float -o " + dir.Path("loud_float.wav"));
  ASSERT_EQ(f.status, 0) << f.err;
  const render::WavData floats = render::ReadWav(dir.Path("loud_float.wav"));
  std::size_t beyond = 0;
  float peak = 0;
  for (float x : floats.interleaved)
    beyond += std::fabs(x) > 1.0f, peak = std::max(peak, std::fabs(x));
  EXPECT_GT(beyond, 1000u);
  EXPECT_EQ(std::stoul(m[1]), beyond);
  EXPECT_NEAR(std::stod(m[2]), 20 * std::log10(peak), 0.06);
  // The 24-bit file holds full scale at most.
  const render::WavData pcm = render::ReadWav(wav);
  for (float x : pcm.interleaved) ASSERT_LE(std::fabs(x), 1.0f);
}

TEST(NewUserClipping, FloatOutputKeepsValuesBeyondFullScaleAndSaysSo) {
  ScratchDir dir;
  const std::string wav = dir.Path("loud.wav");
  const Result r = RunMsdsynth(dir, "render " + LoudSine(dir) + " --seconds 1 --float -o " + wav);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("beyond full scale (peak +"), std::string::npos) << r.err;
  const render::WavData floats = render::ReadWav(wav);
  float peak = 0;
  for (float x : floats.interleaved) peak = std::max(peak, std::fabs(x));
  EXPECT_GT(peak, 2.0f);
}

TEST(NewUserSummary, RenderEndsWithOneLineOfWhatItWrote) {
  ScratchDir dir;
  const std::string wav = dir.Path("sine.wav");
  const Result r = RunMsdsynth(dir, "render sine --seconds 2 -o " + wav);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  const std::regex line(
      R"(^msdsynth: render: wrote .*sine\.wav: 2\.000 s, 1 ch, 48000 Hz, 24-bit; peak (-[0-9.]+) dBFS, 0 samples clipped; [0-9.]+ s\n$)");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.err, m, line)) << r.err;
  const render::WavData pcm = render::ReadWav(wav);
  float peak = 0;
  for (float x : pcm.interleaved) peak = std::max(peak, std::fabs(x));
  EXPECT_NEAR(std::stod(m[1]), 20 * std::log10(peak), 0.06);
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress line off a terminal";
  const Result quiet = RunMsdsynth(dir, "render sine --seconds 2 --quiet -o " + wav);
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
}

TEST(NewUserSummary, SimulateAndSpectrogramEndWithOneLine) {
  ScratchDir dir;
  const Result sim = RunMsdsynth(dir, "simulate " + std::string(MSD_EXAMPLES) +
                                          "/string.msd --ticks 100 -o " + dir.Path("s.csv"));
  ASSERT_EQ(sim.status, 0) << sim.err;
  EXPECT_TRUE(std::regex_match(
      sim.err,
      std::regex(
          R"(^msdsynth: simulate: wrote .*s\.csv: 2222 rows, 100 ticks of 22 masses; [0-9.]+ s\n$)")))
      << sim.err;
  ASSERT_EQ(RunMsdsynth(dir, "render sine --seconds 2 --quiet -o " + dir.Path("a.wav")).status, 0);
  const Result spec =
      RunMsdsynth(dir, "spectrogram " + dir.Path("a.wav") + " -o " + dir.Path("a.png"));
  ASSERT_EQ(spec.status, 0) << spec.err;
  EXPECT_TRUE(std::regex_match(
      spec.err,
      std::regex(
          R"(^msdsynth: spectrogram: wrote .*a\.png: 2\.000 s of .*a\.wav, peak -[0-9.]+ dBFS, 0 samples beyond full scale; [0-9.]+ s\n$)")))
      << spec.err;
}

// compare's --json and --png, and check's --junit, end with a line of what they wrote.
TEST(NewUserSummary, CompareAndCheckSayWhatTheyWrote) {
  ScratchDir dir;
  ASSERT_EQ(RunMsdsynth(dir, "render sine --seconds 1 --quiet -o " + dir.Path("a.wav")).status, 0);
  const Result cmp = RunMsdsynth(dir, "compare " + dir.Path("a.wav") + " " + dir.Path("a.wav") +
                                          " --json " + dir.Path("c.json"));
  ASSERT_EQ(cmp.status, 0) << cmp.err;
  EXPECT_TRUE(std::regex_search(
      cmp.err, std::regex(R"(msdsynth: compare: wrote .*c\.json: [0-9]+ channels compared\n)")))
      << cmp.err;
  std::filesystem::create_directories(dir.Path("cases"));
  dir.Write("cases/sine.check.toml",
            "scene = \"" + std::string(MSD_PRESETS) + "/sine/sine.toml\"\nseconds = 1\n");
  const Result chk =
      RunMsdsynth(dir, "check " + dir.Path("cases") + " --update --junit " + dir.Path("j.xml"));
  ASSERT_EQ(chk.status, 0) << chk.err;
  EXPECT_TRUE(
      std::regex_search(chk.err, std::regex(R"(msdsynth: check: wrote .*j\.xml: 1 cases\n)")))
      << chk.err;
}

// On a terminal (script(1) gives the program one), work past 2 s draws a line in place; with
// --quiet it does not. MSD_PROGRESS_AFTER=0 stands for a long render (app/progress.h) so that
// the test takes a second, not a long render's time.
TEST(NewUserSummary, ALongRenderShowsProgressOnATerminalOnly) {
  ScratchDir dir;
  const std::string wav = dir.Path("long.wav");
  auto onTerminal = [&](const std::string& extra) {
    const std::string log = dir.Path("tty.txt");
    const std::string cmd = "MSD_PROGRESS_AFTER=0 script -qfec \"'" + Binary() +
                            "' render string --seconds 4 " + extra + " -o " + wav + "\" " + log +
                            " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return ReadFile(log);
  };
  const std::string shown = onTerminal("");
  EXPECT_GE(CountOf(shown, "\r\033[Krender: "), 2) << "updated in place: " << shown;
  EXPECT_NE(shown.find("\r\033[Kmsdsynth: render: wrote"), std::string::npos)
      << "the line cleared before the summary: " << shown;
  const std::string quiet = onTerminal("--quiet");
  EXPECT_EQ(quiet.find("render: "), std::string::npos) << quiet;
  // Off a terminal, with the same setting: no line at all.
  setenv("MSD_PROGRESS_AFTER", "0", 1);
  const Result piped = RunMsdsynth(dir, "render string --seconds 4 -o " + wav);
  unsetenv("MSD_PROGRESS_AFTER");
  EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
}

// --- 2: gestures are the demo ---------------------------------------------------------------

// A standard MIDI file with one track and no events.
std::string EmptyMidi(const ScratchDir& dir) {
  const unsigned char bytes[] = {'M', 'T', 'h', 'd', 0,   0, 0, 6, 0, 0,    0,    1,    0,
                                 96,  'M', 'T', 'r', 'k', 0, 0, 0, 4, 0x00, 0xFF, 0x2F, 0};
  const std::string path = dir.Path("empty.mid");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
  return path;
}

double Rms(const std::string& wav) {
  const render::WavData d = render::ReadWav(wav);
  double sum = 0;
  for (float x : d.interleaved) sum += static_cast<double>(x) * x;
  return d.interleaved.empty() ? 0 : std::sqrt(sum / d.interleaved.size());
}

TEST(NewUserGestures, AnEmptyMidiFileGivesSilenceAndDemoBringsThemBack) {
  ScratchDir dir;
  const std::string midi = EmptyMidi(dir);
  auto render = [&](const std::string& options) {
    const std::string wav = dir.Path("out.wav");
    const Result r =
        RunMsdsynth(dir, "render string --seconds 0.5 --quiet " + options + " -o " + wav);
    EXPECT_EQ(r.status, 0) << r.err;
    return Rms(wav);
  };
  EXPECT_GT(render(""), 1e-3) << "without --midi the scene's gestures play";
  EXPECT_EQ(render("--midi " + midi), 0.0) << "an empty MIDI file: silence";
  EXPECT_GT(render("--midi " + midi + " --demo"), 1e-3);
  EXPECT_EQ(render("--no-gestures"), 0.0);
}

TEST(NewUserGestures, PlayIsSilentUntilPlayedUnlessDemo) {
  ScratchDir dir;
  auto play = [&](const std::string& options) {
    const std::string wav = dir.Path("rec.wav");
    const Result r = RunMsdsynth(dir, "play string --audio-api none --quiet --seconds 0.5 " +
                                          options + " --record " + wav + " </dev/null");
    EXPECT_EQ(r.status, 0) << r.err;
    return Rms(wav);
  };
  EXPECT_EQ(play(""), 0.0);
  EXPECT_GT(play("--demo"), 1e-3);
}

// --- 7: one stability line a link group -----------------------------------------------------

std::string StiffChain(const ScratchDir& dir) {
  return dir.Write("stiff.toml", R"([model]
dims = 1
tick_rate = 48000
[[generate]]
type = "chain"
name = "c"
count = 66
fixed_ends = true
link = { name = "spring", frequency_hz = 13000 }
)");
}

TEST(NewUserStability, OneLinePerLinkGroupWithTheLargestStableValue) {
  ScratchDir dir;
  const Result r =
      RunMsdsynth(dir, "simulate " + StiffChain(dir) + " --ticks 10 -o " + dir.Path("s.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(CountOf(r.err, "warning:"), 1) << r.err;
  // 64 mobile masses with two links each: ΣK/M = 2 K/M < 4, K/M < 2, f < 48000/4 = 12000 Hz
  // (engine/tuning.h: K = 2 M (1 - cos ω), K/M = 2 at ω = π/2); 13000 Hz is K = 2.26105.
  const std::regex line(
      R"(links 'spring' \(65\): 64 masses are unstable.*stable below stiffness 2 \(now 2\.26105\).*frequency_hz 12000 at 48000)");
  EXPECT_TRUE(std::regex_search(r.err, line)) << r.err;
}

TEST(NewUserStability, StrictMakesAnUnstableSceneAnError) {
  ScratchDir dir;
  const std::string scene = StiffChain(dir);
  const Result sim =
      RunMsdsynth(dir, "simulate " + scene + " --strict --ticks 10 -o " + dir.Path("s.csv"));
  EXPECT_EQ(sim.status, 1) << sim.err;
  EXPECT_NE(sim.err.find("error: links 'spring'"), std::string::npos) << sim.err;
  EXPECT_FALSE(fs::exists(dir.Path("s.csv")));
  const Result render =
      RunMsdsynth(dir, "render " + scene + " --strict --seconds 0.1 -o " + dir.Path("s.wav"));
  EXPECT_EQ(render.status, 1) << render.err;
  EXPECT_NE(render.err.find("links 'spring'"), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(dir.Path("s.wav")));
}

}  // namespace
}  // namespace msd::cli::test

namespace msd::cli::test {
namespace {

// --- 8: the live terminal -------------------------------------------------------------------

TEST(NewUserTerminal, PlayPrintsItsBannerAndAnswersEveryCommand) {
  ScratchDir dir;
  dir.Write("in.txt", "help\nhelp cc\ncc 1 64\nnote 60 90\noff 60\n");
  const Result r =
      RunMsdsynth(dir, "play additive --audio-api none --seconds 1 <" + dir.Path("in.txt"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("additive binds:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CC 1: K of links"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("keys "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  tickrate HZ: "), std::string::npos) << "help: " << r.err;
  EXPECT_NE(r.err.find("\ncc NUMBER VALUE: "), std::string::npos) << "help cc: " << r.err;
  EXPECT_NE(r.err.find("ok: cc 1 64"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ok: note 60 90 (note on"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ok: off 60 (note off)"), std::string::npos) << r.err;
}

// With a terminal on stdin (script(1) gives one) the status line is not drawn over in place.
TEST(NewUserTerminal, TheStatusLineIsNotDrawnUnderTypedText) {
  ScratchDir dir;
  const std::string log = dir.Path("tty.txt");
  const std::string cmd = "script -qfec \"'" + Binary() +
                          "' play sine --audio-api none --seconds 1.2\" " + log +
                          " </dev/null >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string text = ReadFile(log);
  EXPECT_NE(text.find("stopped"), std::string::npos) << text;
  EXPECT_EQ(text.find("\rcpu"), std::string::npos) << text;
}

}  // namespace
}  // namespace msd::cli::test
