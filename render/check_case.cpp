#include "render/check_case.h"

#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <string_view>

#include "fileformats/midi_file.h"
#include "fileformats/wav_writer.h"
#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/toml_fields.h"
#include "render/default_note.h"
#include "render/offline_render.h"

namespace msd::render {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kCaseSuffix = ".check.toml";

std::string StemOf(const fs::path& path) {
  std::string name = path.filename().string();
  if (name.size() > kCaseSuffix.size() &&
      name.compare(name.size() - kCaseSuffix.size(), kCaseSuffix.size(), kCaseSuffix) == 0)
    name.resize(name.size() - kCaseSuffix.size());
  return name;
}

}  // namespace

CheckCase LoadCheckCase(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  const TomlFields t(root, path, "");
  t.Only({"scene", "midi", "seconds", "rate", "block", "tolerance_db", "frame_tolerance_db",
          "max_hz"});
  const fs::path dir = fs::path(path).parent_path();
  CheckCase c;
  c.file = path;
  c.stem = StemOf(path);
  c.golden = (dir / (c.stem + ".golden.flac")).string();
  const std::string scene = t.String("scene");
  if (scene.empty()) t.Fail("scene", "must name a scene file or a bundled preset");
  const fs::path beside = dir / scene;
  std::error_code ec;
  if (fs::is_regular_file(beside, ec))
    c.scene = beside.string();
  else if (!FindPreset(scene).empty() && scene.find('/') == std::string::npos)
    c.scene = scene;
  else
    t.Fail("scene", "no file " + beside.string() + " and no bundled preset '" + scene + "'");
  const std::string midi = t.String("midi", "");
  if (!midi.empty()) {
    c.midi = (dir / midi).string();
    if (!fs::is_regular_file(c.midi, ec)) t.Fail("midi", "no file " + c.midi);
  }
  c.seconds = t.Number("seconds", 0.0, 0.0, 3600.0);
  c.rate = t.Number("rate", 48000.0, 22050.0, 192000.0);
  c.block = static_cast<int>(t.Integer("block", 256, 1, 8192));
  c.compare.tolerance.meanAbsDb = t.Number("tolerance_db", c.compare.tolerance.meanAbsDb, 0.0, 1e3);
  c.compare.tolerance.worstFrameLsd =
      t.Number("frame_tolerance_db", c.compare.tolerance.worstFrameLsd, 0.0, 1e3);
  c.compare.maxHz = t.Number("max_hz", 0.0, 0.0, 1e6);
  return c;
}

WavData RenderCheckCase(const CheckCase& c) {
  auto scene = LoadScene(c.scene);
  const SceneDef& def = scene->Def();
  OfflineRenderOptions ro;
  ro.seconds = c.seconds > 0 ? c.seconds : def.defaultSeconds;
  ro.sampleRate = c.rate;
  ro.blockFrames = c.block;
  const std::string midi = !c.midi.empty() ? c.midi : def.demoMidi;
  if (!midi.empty()) ro.midi = ReadMidiFile(midi);
  ro.gestures = c.midi.empty();  // a case's own MIDI replaces the scene's demo gestures
  if (midi.empty()) ro.midi = DefaultNote(def);
  OfflineRenderResult result = RenderOffline(scene, ro);
  WavData out;
  out.sampleRate = static_cast<int>(c.rate);
  out.channels = result.channels;
  out.interleaved = std::move(result.interleaved);
  for (float& x : out.interleaved) x = std::clamp(x, -1.0f, 1.0f);
  return out;
}

std::string GoldenPath(const CheckCase& c, int channels) {
  if (channels <= kMaxFlacChannels) return c.golden;
  return c.golden.substr(0, c.golden.size() - 5) + ".wav";  // STEM.golden.flac's .flac
}

void WriteGolden(const std::string& path, const WavData& sound) {
  WavFormat format;
  format.sampleRate = sound.sampleRate;
  format.channels = sound.channels;
  format.sample = WavSampleFormat::kPcm24;
  const bool wav = path.size() >= 4 && path.compare(path.size() - 4, 4, ".wav") == 0;
  format.container = wav ? SoundContainer::kWav : SoundContainer::kFlac;
  WriteWav(path, format, sound.interleaved);
}

}  // namespace msd::render
