// MIDI bindings beyond notes and CCs (issue 4): pitch bend and aftertouch set link
// parameters through the same [[cc]] tables, with cc = "bend" or "aftertouch".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "instruments/play/scene_player.h"
#include "instruments/scene/scene.h"

namespace msd {
namespace {

// Two damped bobs on springs to fixed anchors; bend sets L0 of the first, aftertouch of the
// second. A bob settles at anchor + L0, so its position reads the bound value back.
const char* kScene = R"(
[model]
dims = 1
tick_rate = 1000
[[mass]]
name = "anchor"
mobile = false
position = [0]
[[mass]]
name = "bob1"
position = [1]
[[mass]]
name = "bob2"
position = [1]
[[link]]
name = "a"
mass1 = "bob1"
mass2 = "anchor"
stiffness = 0.01
damping = 0.1
[[link]]
name = "b"
mass1 = "bob2"
mass2 = "anchor"
stiffness = 0.01
damping = 0.1
[[cc]]
cc = "bend"
param = "L0"
links = "a"
out = [0.5, 1.5]
[[cc]]
cc = "aftertouch"
param = "L0"
links = "b"
out = [1.0, 3.0]
)";

std::string WriteScene(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "msd_test_bindings";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// Plays `midi` at the start, then 2 s of silence at 48 kHz; returns the bobs' positions.
std::pair<double, double> Settle(const std::vector<MidiMessage>& midi) {
  ScenePlayer p(LoadScene(WriteScene("bend.toml", kScene)), 48000, 256);
  std::vector<float> out(256);
  p.Process(midi, out, 256);
  for (int b = 0; b < 375; ++b) p.Process({}, out, 256);
  return {p.MassValue(1, 0, 0), p.MassValue(2, 0, 0)};
}

TEST(Bindings, PitchBendAndAftertouchSetTheirLinksRestLength) {
  // Bend fully up (14 bits 16383: data1 = 0x7F, data2 = 0x7F), channel pressure 127.
  auto [up1, up2] = Settle({{0, 0xE0, 0x7F, 0x7F}, {0, 0xD0, 127, 0}});
  EXPECT_NEAR(up1, 1.5, 1e-3);
  EXPECT_NEAR(up2, 3.0, 1e-3);
  // Bend fully down (0), polyphonic pressure 0 on key 60.
  auto [down1, down2] = Settle({{0, 0xE0, 0, 0}, {0, 0xA0, 60, 0}});
  EXPECT_NEAR(down1, 0.5, 1e-3);
  EXPECT_NEAR(down2, 1.0, 1e-3);
  // The centre of the bend (8192: data1 = 0, data2 = 0x40) is the middle of the range.
  auto [centre1, rest2] = Settle({{0, 0xE0, 0x00, 0x40}});
  EXPECT_NEAR(centre1, 1.0, 1e-3);
  EXPECT_NEAR(rest2, 1.0, 1e-3);  // no pressure sent: L0 as created (the length 1)
}

TEST(Bindings, AnUnknownControllerNameIsRefusedWithItsLine) {
  std::string text = kScene;
  text.replace(text.find("cc = \"bend\""), 11, "cc = \"wheel\"");
  const std::string path = WriteScene("wheel.toml", text);
  try {
    LoadScene(path);
    FAIL() << "a scene with cc = \"wheel\" loaded";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("wheel.toml:28: cc[0].cc:"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace msd
