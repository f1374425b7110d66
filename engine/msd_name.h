// What a name of a mass or a link may be (docs/reliability.md, "Names"): a non-empty word of
// printable characters that is not a number. Scenes, scripts, edits and OSC say so in the same
// words. A name of "" or "0" could never be named again (a number names a creation number), a
// space, '#' or ';' cannot be written in a script, control bytes and broken UTF-8 cannot be
// shown.
#pragma once

#include <string>
#include <string_view>

namespace msd {

// "" when `name` is a name, else the problem in words ("is empty", "is a number (a number
// names a creation number)", "has a space, a control byte, '#' or ';' (a name is one word)",
// "is not valid UTF-8").
std::string NameProblem(std::string_view name);

}  // namespace msd
