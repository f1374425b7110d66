#pragma once
// Write-then-rename: output goes to "PATH.tmp" and is renamed onto PATH only when complete, so a
// refused or failed render never leaves a half-written file at PATH.

#include <string>

namespace msd::render {

// "PATH.tmp", next to PATH so that the rename stays on one file system (and is atomic).
std::string TempPathFor(const std::string& path);

// Renames TempPathFor(path) onto path. On failure removes the temporary file and throws
// RenderError naming path.
void CommitTempFile(const std::string& path);

// Removes TempPathFor(path) if it exists; never throws.
void DiscardTempFile(const std::string& path) noexcept;

}  // namespace msd::render
