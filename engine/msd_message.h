// The msd message language (report §4.5, annex .1) as typed data: the one parser every way
// in shares. A script line, a terminal line or (next) an OSC message becomes a verb and its
// arguments (MsdArg); ParseMsdMessage checks them and gives an MsdMessage, whose masses and
// links are still named as written. engine/msd_program.h resolves those names and applies
// the message to a model. Parsing throws; nothing here runs on the audio thread.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/defs.h"

namespace msd {

// A refused message or file: what() is one line, "FIELD: problem" from the parser and
// "FILE:LINE: FIELD: problem" once a loader adds where it was.
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class MsdVerb : std::uint8_t {
  kMass,  // creation (§4.5.1)
  kLink,
  kTangentialLink,
  kNormalLink,
  kDeleteMass,
  kDeleteLink,
  kForce,  // dynamic parameters (§4.5.4): on masses, along one axis
  kPosition,
  kSpeed,
  kWallMin,  // of the space, along one axis
  kWallMax,
  kSetMass,
  kSetFixed,
  kSetMobile,
  kSetStiffness,  // on links
  kSetDamping,
  kSetGroundDamping,
  kSetRestLength,
  kSetMinLength,
  kSetMaxLength,
  kSetPower,
  kSetLinkKind,  // an extension: msd has no message for it
  kGrabMass,
  kBang,           // compute the next state (§4.5.2)
  kRestore,        // msdsynth's `restore`: back to the state at load (was `reset`)
  kClear,          // msd's `reset`: no mass, no link, numbers from 0 again; the walls stay
  kGet,            // attributes (§4.5.3)
  kSetMassName,    // msd's setMassId: a new name for masses
  kSetLinkName,    // msd's setLinkId
  kSetTableScale,  // msd's setLtab: refused (a table link here reads a file, no table length)
  kList,           // msd's massesPosL, massesPosXL..ZL, massesForcesL: one flat list
  kInfos,          // msd's infosL: every mass and link as its creation echo
};

// What `get` answers with, msd's selectors (kLinksPos: the positions of a link's two masses).
enum class MsdSelector : std::uint8_t {
  kMassesPos,
  kMassesSpeeds,
  kMassesForces,
  kLinksLengths,
  kLinksPos
};

// How an answer names what it answers, which makes msd's outlet name (MsdAnswerName): `get SEL`
// answers `SEL NO ...` (kEach), `get SELName` `SELName ID ...`, `get SELMean` and `get SELStd`
// the statistic over every element, `get SEL NO` `SELNo NO ...`, `get SEL NAME` `SELId ID ...`;
// kList is massesPosL's flat list, kInfo infosL's `Mass` and `Link` echoes.
enum class MsdGetForm : std::uint8_t { kEach, kName, kMean, kStd, kNo, kId, kList, kInfo };

// msd's name of an answer: "massesPosNo", "linksLenghtsMean", "massesPosXL" (axis 0..2 of a
// kList, -1 for every axis), "Mass" or "Link" (kInfo of masses or links).
const char* MsdAnswerName(MsdSelector selector, MsdGetForm form, int axis = -1);

// The masses or links a message names: a creation number, or a name that stands for every
// element carrying it when the message runs.
struct MsdRef {
  int id = -1;       // a creation number >= 0, or -1 for a name
  std::string name;  // when id < 0
};

struct MsdMessage {
  MsdVerb verb = MsdVerb::kBang;
  MsdRef target;       // the masses (links) the verb acts on; link creation: mass 1
  MsdRef second;       // link creation: mass 2
  std::string name;    // creation: the new element's name
  int axis = 0;        // 0-based: force/pos/speed, walls
  double value = 0;    // force, position, speed, wall, M, or the set* value
  bool mobile = true;  // mass: mobile or fixed; grabMass: grab (true) or let go
  LinkParams link;     // link creation (link.kind also: setLinkKind)
  int vectorSize = 0;  // values used in `vector`
  std::array<double, kMaxDims> vector{};           // mass position, link direction, grab point
  MsdSelector selector = MsdSelector::kMassesPos;  // get
  MsdGetForm form = MsdGetForm::kEach;             // get, massesPosL..., infosL
  std::vector<MsdRef> elements;  // get SEL e1 e2 ...: each named element, answered in turn
  int rangeLast = -1;  // OSC's get N1 N2: the last creation number (target.id is the first)
  std::string table;   // tabLink: the file of its force table, as written
  int restoreId = -1;  // undelete: the creation number a deleted mass or link is made again with
};

// One argument as it arrived: text (a script or terminal word) or a number (OSC's i and f).
struct MsdArg {
  std::string_view text;
  double number = 0;
  bool isNumber = false;
};

// Checks the verb's arguments for a model of `dims` dimensions. Throws ScriptError
// "FIELD: problem" naming the argument.
MsdMessage ParseMsdMessage(std::string_view verb, std::span<const MsdArg> args, int dims);
// The same for whitespace-separated words ("setK chain 0.3").
MsdMessage ParseMsdText(std::string_view text, int dims);
// Splits text into words (no allocation beyond `out`).
void SplitWords(std::string_view text, std::vector<std::string_view>& out);

// Whether a verb can change what a tick computes over (masses, links, kinds, mobility,
// the groups of the tick plan): the ones a copy of the model must follow.
bool IsStructural(MsdVerb verb);
bool CreatesElements(MsdVerb verb);
// Whether a verb's target names links (delete link, the link parameters), not masses.
bool TargetsLinks(MsdVerb verb);

// A token as echoed in an error line: its first 80 characters, then "…" when it was longer
// (a 10 MB token is not repeated whole).
std::string EchoToken(std::string_view token);

// A vector of `n` values that is finite and not zero: an oriented link's direction.
bool IsUsableDirection(const double* v, int n);

}  // namespace msd
