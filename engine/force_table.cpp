#include "engine/force_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/input_file.h"

namespace msd {

namespace {
// A force table file: at most 2^20 points, in a regular file of at most 16 MB
// (engine/input_file.h; a FIFO or /dev/zero is refused by name).
constexpr std::size_t kMaxPoints = std::size_t{1} << 20;
}  // namespace

ForceTable ForceTable::FromPoints(std::vector<double> elongation, std::vector<double> force) {
  if (elongation.size() < 2 || elongation.size() != force.size())
    throw std::runtime_error("force table needs at least two points");
  for (size_t i = 1; i < elongation.size(); ++i)
    if (!(elongation[i] > elongation[i - 1]))
      throw std::runtime_error("force table elongations must increase");
  ForceTable t;
  t.elongation_ = std::move(elongation);
  t.force_ = std::move(force);
  return t;
}

ForceTable ForceTable::Load(const std::string& path) {
  std::string text, why;
  if (!ReadInputFile(path, kMaxTableFileBytes, text, why)) {
    if (why.starts_with("cannot open"))
      throw std::runtime_error(path + ": cannot open force table");
    throw std::runtime_error(path + ": force table " + why);
  }
  std::istringstream in(text);
  std::vector<double> e, f;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r\f\v") == std::string::npos) continue;  // blank line
    std::istringstream ss(line);
    double a, b;
    std::string rest;
    // Every line that is not blank is a point: "l.5 7", "nan 1" or "hello world" is refused.
    if (!(ss >> a) || !(ss >> b) || (ss >> rest) || !std::isfinite(a) || !std::isfinite(b))
      throw std::runtime_error(path + ":" + std::to_string(lineNo) +
                               ": expected two finite numbers 'elongation force'");
    if (!e.empty() && !(a > e.back()))
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": elongation must increase");
    if (e.size() >= kMaxPoints)
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": more than " +
                               std::to_string(kMaxPoints) + " points");
    e.push_back(a);
    f.push_back(b);
  }
  if (e.size() < 2) throw std::runtime_error(path + ": force table needs at least two points");
  ForceTable t = FromPoints(std::move(e), std::move(f));
  t.source_ = path;
  return t;
}

double ForceTable::operator()(double x) const {
  auto it = std::upper_bound(elongation_.begin(), elongation_.end(), x);
  size_t i = static_cast<size_t>(it - elongation_.begin());
  i = std::clamp<size_t>(i, 1, elongation_.size() - 1);
  const double x0 = elongation_[i - 1], x1 = elongation_[i];
  const double t = (x - x0) / (x1 - x0);
  return force_[i - 1] + t * (force_[i] - force_[i - 1]);
}

}  // namespace msd
