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

// The fuzz build (-DMSD_FUZZ=ON defines FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION for every
// target, as libFuzzer's documentation asks) has smaller bounds than these and engine/defs.h's
// kMaxMasses and kMaxLinks. Within those a 60-byte scene makes a model of millions of elements
// (or a flock whose search compares millions of pairs) that takes seconds to load and tick
// under ASan+UBSan: a legal scene, not a bug, but over the 1 s a fuzz input may take, so a run
// stopped on it and found nothing else (issue 28). The bounds keep the slowest scene the loader
// accepts well under 1 s there (docs/reliability.md, "The fuzz build's bounds", measured).
// Other builds do not have them: their limits and behaviour are those of engine/defs.h.
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
inline constexpr bool kFuzzBuild = true;
#else
inline constexpr bool kFuzzBuild = false;
#endif
// A scene's masses and links together (its script's too), times its dims, its [model] substeps
// and the models of [scene] polyphony (the scene and its copies): what a tick evaluates.
inline constexpr long long kMaxFuzzSceneElements = 1LL << 15;  // 32,768
// A flock's count x count x dims, in every dimension (the other builds: above 3-D only).
inline constexpr long long kMaxFuzzFlockPairWork = 1LL << 17;  // 131,072

}  // namespace msd
