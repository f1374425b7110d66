// The JUnit XML of `msdsynth check --junit`: one testcase a case, its figures in the failure
// message, so that CI systems (GitLab, Jenkins, GitHub test reporters) list the cases.
#pragma once

#include <string>
#include <vector>

namespace msd::app {

struct JunitCase {
  std::string name;    // the case's stem
  std::string file;    // the .check.toml
  double seconds = 0;  // time taken
  enum class Status { kPassed, kFailed, kError } status = Status::kPassed;
  std::string message;  // one line: the comparison's line, or the error
  std::string details;  // the failure's text (more lines), may be empty
};

std::string JunitXml(const std::string& suite, const std::vector<JunitCase>& cases);

// Writes JunitXml to path, whole or not at all. Throws std::runtime_error naming path.
void WriteJunitXml(const std::string& path, const std::string& suite,
                   const std::vector<JunitCase>& cases);

}  // namespace msd::app
