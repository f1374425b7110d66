// A link's force characteristic read from a text file (report perspective 6.2).
#pragma once

#include <string>
#include <vector>

namespace msd {

// Piecewise-linear spring force against elongation L - L0. Outside the table the end
// segments are extended linearly. The file holds one "elongation force" pair a line,
// in increasing elongation; '#' starts a comment.
class ForceTable {
 public:
  // Throws std::runtime_error naming the file and line on a malformed table.
  static ForceTable Load(const std::string& path);
  static ForceTable FromPoints(std::vector<double> elongation, std::vector<double> force);

  double operator()(double elongation) const;
  const std::vector<double>& Elongations() const { return elongation_; }
  // The file it was read from, as given to Load ("" for FromPoints): what a saved scene and
  // the msd message `tabLink` name it by.
  const std::string& Source() const { return source_; }

 private:
  std::string source_;
  std::vector<double> elongation_;
  std::vector<double> force_;
};

}  // namespace msd
