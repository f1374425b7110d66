// The software rasteriser, the shared screen layout and the PNG sequence of `render --video`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "app/gui/model_view.h"
#include "app/gui/raster.h"
#include "app/gui/video.h"
#include "fileformats/png_io.h"
#include "instruments/play/scene_player.h"
#include "render/offline_render.h"

namespace msd::gui {
namespace {

render::Rgb At(const render::RgbImage& img, int x, int y) {
  const std::uint8_t* p = img.data() + (static_cast<std::size_t>(y) * img.width() + x) * 3;
  return {p[0], p[1], p[2]};
}

TEST(Raster, DiscCoversItsAreaAndBlendsItsEdge) {
  render::RgbImage img(40, 40, {0, 0, 0});
  FillDisc(img, 20, 20, 6.4f, {255, 0, 0, 255});
  EXPECT_EQ(At(img, 20, 20).r, 255);
  EXPECT_EQ(At(img, 24, 20).r, 255);  // inside (distance 4.5)
  EXPECT_EQ(At(img, 28, 20).r, 0);    // outside (distance 8.5)
  EXPECT_EQ(At(img, 20, 20).g, 0);
  const int edge = At(img, 26, 20).r;  // distance 6.5: 0.4 covered
  EXPECT_GT(edge, 60);
  EXPECT_LT(edge, 200);
  int covered = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) covered += At(img, x, y).r > 127;
  EXPECT_NEAR(covered, M_PI * 6.4 * 6.4, 8);  // the area of the disc
}

TEST(Raster, LineJoinsItsEndsOnly) {
  render::RgbImage img(50, 50, {0, 0, 0});
  DrawLine(img, 5, 5, 45, 45, 1.5f, {0, 255, 0, 255});
  EXPECT_GT(At(img, 25, 25).g, 200);
  EXPECT_GT(At(img, 6, 6).g, 200);
  EXPECT_EQ(At(img, 25, 10).g, 0);
  EXPECT_EQ(At(img, 48, 48).g, 0);  // past the end
}

TEST(Raster, ColoursRunRedToWhiteAlongThePartials) {
  const Rgba lo = MassColour(0.0f, true), hi = MassColour(1.0f, true), mid = MassColour(0.5f, true);
  EXPECT_EQ(lo.r, 255);
  EXPECT_EQ(lo.g, 0);
  EXPECT_EQ(hi.g, 255);
  EXPECT_EQ(hi.b, 255);
  EXPECT_EQ(mid.g, 128);
  const Rgba none = MassColour(-1.0f, true);
  EXPECT_FALSE(none.r == 255 && none.g == none.b);  // unmapped masses are not on the ramp
}

SceneSnapshot Points(int dims, std::initializer_list<std::initializer_list<float>> masses) {
  SceneSnapshot s;
  s.Reserve(static_cast<int>(masses.size()), 4, dims);
  s.dims = dims;
  s.massCount = static_cast<int>(masses.size());
  int m = 0;
  for (auto row : masses) {
    int a = 0;
    for (float v : row)
      if (a < dims) s.position[static_cast<std::size_t>(m) * dims + a++] = v;
    s.mobile[m] = 1;
    ++m;
  }
  return s;
}

TEST(ModelView, UnprojectInvertsProjectIn2D3DAndND) {
  for (int dims : {2, 3, 13}) {
    SceneSnapshot s = Points(dims, {{0.1f, -0.4f, 0.3f, 0.2f}, {-0.5f, 0.6f, -0.2f, -0.7f}});
    ModelView v;
    v.SetCanvas(0, 0, 640, 480);
    v.Fit(s);
    v.yaw = 0.9f;
    v.pitch = -0.4f;
    v.axisX = dims > 3 ? 3 : 0;
    v.axisY = 1;
    for (int m = 0; m < 2; ++m) {
      const ScreenPoint p = v.Project(s, m);
      float pt[3];
      std::int8_t axes[3];
      v.Unproject(p.x, p.y, p.depth, pt, axes);
      for (int i = 0; i < 3; ++i) {
        if (axes[i] < 0) continue;
        EXPECT_NEAR(pt[i], s.Position(m, axes[i]), 1e-4)
            << dims << "-D mass " << m << " axis " << int(axes[i]);
      }
      if (dims > 3) {
        EXPECT_EQ(axes[0], 3);
      }
    }
    // The two masses land apart and inside the plot.
    const ScreenPoint a = v.Project(s, 0), b = v.Project(s, 1);
    EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 50);
    EXPECT_TRUE(a.x > 0 && a.x < v.Plot().w && a.y > 0 && a.y < 480);
  }
}

TEST(Snapshot, AdditiveSceneKeysItsMassesAlongThePartials) {
  ScenePlayer player(LoadScene("additive"), 48000, 256);
  const SceneSnapshot s = player.MakeSnapshot();
  ASSERT_EQ(s.massCount, 30);
  EXPECT_EQ(s.linkCount, 29);
  EXPECT_EQ(s.dims, 2);
  auto colourOf = [&](int id) {
    for (int m = 0; m < s.massCount; ++m)
      if (s.massId[m] == id) return s.colour[m];
    return -2.0f;
  };
  EXPECT_FLOAT_EQ(colourOf(25), 0.0f);          // partials 0, 1: red
  EXPECT_FLOAT_EQ(colourOf(3), 14.0f / 15.0f);  // partials 14, 15: nearly white
  EXPECT_FLOAT_EQ(colourOf(0), -1.0f);          // feeds nothing
  EXPECT_GT(s.serial, 0u);
}

std::string Bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

void RenderVideo(const std::string& dir, double seconds) {
  std::filesystem::remove_all(dir);
  VideoWriter video(VideoOptions{dir, 25, 320, 240});
  video.SetSeconds(seconds);
  render::OfflineRenderOptions ro;
  ro.seconds = seconds;
  ro.tickObserver = video.Observer({});
  render::RenderOffline(LoadScene("additive"), ro);
  EXPECT_EQ(video.FramesWritten(), VideoWriter::FrameCount(seconds, 25));
  video.Keep();  // the render succeeded: the frames stay
}

TEST(Video, OneFrameEvery25thOfASecondInSyncAndDeterministic) {
  const auto base =
      std::filesystem::temp_directory_path() / ("msd-video-" + std::to_string(getpid()));
  const std::string a = (base / "a").string(), b = (base / "b").string();
  RenderVideo(a, 1.6);  // the demo grabs mass 25 at 1 s and throws it at 1.09 s
  RenderVideo(b, 1.6);
  EXPECT_EQ(VideoWriter::FrameCount(1.6, 25), 40);
  EXPECT_TRUE(std::filesystem::exists(a + "/frame-00039.png"));
  EXPECT_FALSE(std::filesystem::exists(a + "/frame-00040.png"));
  for (int k : {0, 20, 39}) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%05d.png", k);
    EXPECT_EQ(Bytes(a + name), Bytes(b + name)) << name;
  }
  // At rest until the grab at 1 s (frame 25): frames 0 and 24 show the same model (the time
  // in the corner aside); by frame 39 mass 25 has been thrown.
  auto plotDiff = [&](int k1, int k2) {
    char n1[32], n2[32];
    std::snprintf(n1, sizeof n1, "/frame-%05d.png", k1);
    std::snprintf(n2, sizeof n2, "/frame-%05d.png", k2);
    const auto i1 = render::ReadPng(a + n1), i2 = render::ReadPng(a + n2);
    int differ = 0;
    for (int y = 20; y < i1.height(); ++y)
      for (int x = 0; x < i1.width(); ++x) differ += At(i1, x, y).r != At(i2, x, y).r;
    return differ;
  };
  EXPECT_EQ(plotDiff(0, 24), 0);
  EXPECT_GT(plotDiff(0, 39), 50);
  std::filesystem::remove_all(base);
}

}  // namespace
}  // namespace msd::gui
