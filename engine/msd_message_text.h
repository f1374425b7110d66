// An MsdMessage written back as the text of one msd message (engine/msd_message.h), so that
// ParseMsdText of the text gives the same message: what a saved script's scheduled lines are
// made of when the masses and links they name were renumbered (instruments/scene_writer.h).
#pragma once

#include <string>

#include "engine/msd_message.h"

namespace msd {

// The msd creation verb of a link kind: link, tLink, nLink, sLink or tabLink.
const char* LinkVerb(LinkKind kind);
// The shortest decimal that reads back to the same double ("inf", "-inf" for infinities).
std::string MsdNumber(double v);
// `m` as text for a model of `dims` dimensions. Numbers read back bit for bit.
std::string FormatMsdMessage(const MsdMessage& m, int dims);

}  // namespace msd
