// Limits of the msd message language on what one input may ask for (docs/scenes.md, "Limits";
// the limits on sizes, kMaxMasses and the others, are in engine/defs.h).
#pragma once

#include <cstddef>

namespace msd {

// A name stands for every mass carrying it and every pair is linked: the links made through
// names, by one link message or [[link]] table, and by all of a scene file's or a script's.
inline constexpr long long kMaxLinksByName = 1LL << 16;  // 65,536
// A name, of a mass or a link, in bytes.
inline constexpr std::size_t kMaxNameBytes = 256;
// The elements one `get` names (get massesPos a 3 b ...), each answered in turn.
inline constexpr std::size_t kMaxGetElements = 1024;
// How deep one message may nest messages in it (undelete ID undelete ID ... mass ...).
inline constexpr std::size_t kMaxMsdNesting = 64;

}  // namespace msd
