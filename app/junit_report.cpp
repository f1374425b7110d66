#include "app/junit_report.h"

#include <cstdio>

#include "app/output_file.h"

namespace msd::app {

namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += "&#10;";
        break;
      default:
        // Control characters are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t') break;
        out += c;
    }
  }
  return out;
}

std::string Seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

}  // namespace

std::string JunitXml(const std::string& suite, const std::vector<JunitCase>& cases) {
  int failures = 0, errors = 0;
  double total = 0;
  for (const JunitCase& c : cases) {
    failures += c.status == JunitCase::Status::kFailed;
    errors += c.status == JunitCase::Status::kError;
    total += c.seconds;
  }
  const std::string counts = " tests=\"" + std::to_string(cases.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" time=\"" + Seconds(total) + "\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"msdsynth check\"" + counts + ">\n";
  xml += "  <testsuite name=\"" + Escape(suite) + "\"" + counts + ">\n";
  for (const JunitCase& c : cases) {
    xml += "    <testcase classname=\"" + Escape(suite) + "\" name=\"" + Escape(c.name) +
           "\" file=\"" + Escape(c.file) + "\" time=\"" + Seconds(c.seconds) + "\"";
    if (c.status == JunitCase::Status::kPassed) {
      xml += ">\n      <system-out>" + Escape(c.message) + "</system-out>\n    </testcase>\n";
      continue;
    }
    const char* tag = c.status == JunitCase::Status::kFailed ? "failure" : "error";
    xml += ">\n      <" + std::string(tag) + " message=\"" + Escape(c.message) + "\" type=\"" +
           (c.status == JunitCase::Status::kFailed ? "differs" : "error") + "\">" +
           Escape(c.details.empty() ? c.message : c.details) + "</" + tag + ">\n    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

void WriteJunitXml(const std::string& path, const std::string& suite,
                   const std::vector<JunitCase>& cases) {
  OutputFile out(path);
  const std::string xml = JunitXml(suite, cases);
  std::fputs(xml.c_str(), out.get());
  out.Commit();
}

}  // namespace msd::app
