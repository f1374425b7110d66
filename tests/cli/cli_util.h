#pragma once
// Helpers for the tests that run `msdsynth`: run it, read its CSV, a scratch directory.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace msd::cli::test {

// A two-mass msd script that loads: the hostile CLI tests write it where a scene is expected.
inline constexpr const char* kScript =
    "dims 1\nmass a mobile 1 0\nmass b fixed 1 1\nlink l a b 0.1 0.01\n";

// The binary under test: ctest sets MSDSYNTH to $<TARGET_FILE:msdsynth>. Missing, every test
// fails: a CLI test that quietly passes without the binary would prove nothing.
inline std::string Binary() {
  const char* path = std::getenv("MSDSYNTH");
  if (!path || !std::filesystem::exists(path)) {
    ADD_FAILURE() << "MSDSYNTH must name the msdsynth binary (ctest sets it)";
    return "/nonexistent/msdsynth";
  }
  return path;
}

class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("msd_cli_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }

 private:
  std::filesystem::path dir_;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int status = -1;
  std::string out, err;
};

// Runs `msdsynth ARGS` with stdout and stderr captured in `dir`.
inline Result RunMsdsynth(const ScratchDir& dir, const std::string& args) {
  const std::string out = dir.Path("stdout.txt"), err = dir.Path("stderr.txt");
  const std::string cmd = "'" + Binary() + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  return r;
}

struct Csv {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};

inline Csv ParseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    csv.rows.push_back(cells);
  }
  return csv;
}

inline int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace msd::cli::test
