// Inputs are regular files, opened without blocking, with a size limit per kind
// (docs/reliability.md, "Inputs"). A FIFO, a device or a directory is refused by name before
// anything is read from it: a FIFO would block the load (and over OSC the control thread), a
// device such as /dev/zero would never end.
#pragma once

#include <cstdint>
#include <string>

namespace msd {

// The size limits, by kind of input.
inline constexpr std::uint64_t kMaxSceneFileBytes = std::uint64_t{16} << 20;   // .toml scenes
inline constexpr std::uint64_t kMaxScriptFileBytes = std::uint64_t{16} << 20;  // .msd scripts
inline constexpr std::uint64_t kMaxTableFileBytes = std::uint64_t{16} << 20;   // force tables
inline constexpr std::uint64_t kMaxSoundFileBytes = std::uint64_t{1} << 30;    // sound, goldens

// Opens `path` for reading without blocking and checks that it is a regular file of at most
// `maxBytes`. Returns the open descriptor (the caller closes it), or -1 with `why` set to
// what is wrong, in words: "cannot open (No such file or directory)", "is a directory, not a
// file", "is a FIFO, not a regular file", "is 17000000 bytes; at most 16777216 (16 MB)".
int OpenInputFile(const std::string& path, std::uint64_t maxBytes, std::string& why);

// The whole file, read through OpenInputFile; false with `why` when it is refused or cannot
// be read.
bool ReadInputFile(const std::string& path, std::uint64_t maxBytes, std::string& text,
                   std::string& why);

}  // namespace msd
