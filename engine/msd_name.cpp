#include "engine/msd_name.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace msd {

namespace {

bool IsNumber(std::string_view s) {
  // As the message parser reads numbers (std::from_chars, then strtod's inf and nan).
  double v = 0;
  const char* end = s.data() + s.size();
  const char* from = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(from, end, v);
  if (ec == std::errc() && ptr == end) return true;
  const std::string text(s);
  char* stop = nullptr;
  std::strtod(text.c_str(), &stop);
  return !text.empty() && stop == text.c_str() + text.size();
}

// The length of the UTF-8 sequence at s[i], or 0 when it is not one.
std::size_t Utf8Length(std::string_view s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c < 0x80           ? 1
                        : (c >> 5) == 0x6  ? 2
                        : (c >> 4) == 0xE  ? 3
                        : (c >> 3) == 0x1E ? 4
                                           : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  if (n == 2 && c < 0xC2) return 0;  // overlong
  return n;
}

}  // namespace

std::string NameProblem(std::string_view name) {
  if (name.empty()) return "is empty";
  for (std::size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c <= 0x20 || c == 0x7F || c == '#' || c == ';')
      return "has a space, a control byte, '#' or ';' (a name is one word of printable "
             "characters)";
    const std::size_t n = Utf8Length(name, i);
    if (n == 0) return "is not valid UTF-8";
    i += n;
  }
  if (IsNumber(name)) return "is a number (a number names a creation number)";
  return "";
}

}  // namespace msd
