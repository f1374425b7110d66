// The one write helper of every output (issue 11): devices and FIFOs are written in place, a
// user's own OUT.tmp is never touched, and an output that is (or resolves to) an input is
// refused before anything is written.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fileformats/atomic_file.h"
#include "fileformats/png_io.h"
#include "fileformats/render_error.h"
#include "fileformats/rgb_image.h"
#include "fileformats/wav_writer.h"
#include "test_util.h"

namespace msd::render {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(OutputTarget, FifoIsWrittenInPlaceNotReplaced) {
  ScratchDir dir;
  const std::string fifo = dir.Path("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // so that writers can open
  ASSERT_GE(reader, 0);
  WritePng(fifo, RgbImage(4, 4, Rgb{}));  // libsndfile refuses pipes; a PNG goes through
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a regular file";
  char buf[4096];
  EXPECT_GT(::read(reader, buf, sizeof buf), 0);  // the PNG went through the pipe
  ::close(reader);
  EXPECT_EQ(test::TempFilesBeside(fifo), 0);
}

TEST(OutputTarget, DevNullIsWrittenInPlace) {
  const OutputTarget t("/dev/null");
  EXPECT_TRUE(t.inPlace());
  EXPECT_EQ(t.writePath(), "/dev/null");
}

TEST(OutputTarget, AUsersOwnTmpFileIsLeftAlone) {
  ScratchDir dir;
  const std::string out = dir.Path("out.wav");
  { std::ofstream(out + ".tmp") << "mine"; }
  WriteWav(out, {8000, 1}, std::vector<float>(100, 0.1f));
  EXPECT_EQ(Slurp(out + ".tmp"), "mine");
  EXPECT_TRUE(fs::exists(out));
  EXPECT_EQ(test::TempFilesBeside(out), 1);  // only the user's own
}

TEST(OutputTarget, AnInputOrALinkToItIsRefusedAndKept) {
  ScratchDir dir;
  const std::string in = dir.Path("scene.toml");
  { std::ofstream(in) << "[model]\n"; }
  fs::create_symlink(in, dir.Path("link.toml"));
  RegisterInput(in);
  for (const std::string& out : {in, dir.Path("link.toml"), dir.Path("./scene.toml")}) {
    try {
      WriteWav(out, {8000, 1}, std::vector<float>(10, 0.1f));
      ADD_FAILURE() << out << " should be refused";
    } catch (const RenderError& e) {
      EXPECT_NE(std::string(e.what()).find("is an input of this command"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(Slurp(in), "[model]\n");
  EXPECT_EQ(test::TempFilesBeside(in), 0);
}

TEST(OutputTarget, UncommittedTemporaryIsRemoved) {
  ScratchDir dir;
  const std::string out = dir.Path("x.csv");
  {
    const OutputTarget t(out);
    EXPECT_FALSE(t.inPlace());
    EXPECT_TRUE(fs::exists(t.writePath()));
  }
  EXPECT_EQ(test::TempFilesBeside(out), 0);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace msd::render
