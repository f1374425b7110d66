// Resolve and Apply: the typed msd messages of engine/msd_message.h, bound to one model.
//
// Resolve (off the audio thread; may allocate and throw) checks a message against the model
// as it is when the message would run, and turns it into an MsdOp: plain data, with its
// names as ids in the model's name table and its creation numbers kept as they are. A copy
// of the model shares those ids, so a program resolved on one copy runs on another.
//
// Apply (any thread, noexcept, no allocation) runs one op. Each target is looked up when the
// op runs: creation numbers never change and are never reused, and a name stands for every
// element that carries it then, as in msd. A target that no longer exists makes the op a
// counted no-op (kMissing), never an index into the wrong element; a creation beyond the
// room reserved is refused and counted (kNoRoom), never allocated.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/msd_message.h"

namespace msd {

// Masses or links as an op names them.
struct MsdTarget {
  enum class Kind : std::uint8_t { kAll, kId, kName, kRange };
  Kind kind = Kind::kAll;
  int id = -1, last = -1;    // kId: id; kRange: id..last (creation numbers)
  std::uint32_t nameId = 0;  // kName
};

struct MsdOp {
  MsdVerb verb = MsdVerb::kBang;
  MsdTarget target, second;
  std::uint32_t nameId = 0;   // creation: the new element's name
  std::int32_t newName = -1;  // creation: the index in MsdProgram::names of a name the model
                              // may not hold yet (it is adopted as nameId)
  int axis = 0;
  double value = 0;
  bool mobile = true;
  LinkParams link;  // link creation (link.kind also: setLinkKind)
  std::array<double, kMaxDims> vector{};
  MsdSelector selector = MsdSelector::kMassesPos;
  MsdGetForm form = MsdGetForm::kEach;
  std::uint32_t tableId = TableList::kNone;  // tabLink: the table's id in the model's list
  std::int32_t newTable = -1;  // tabLink: the index in MsdProgram::tables of a table the model
                               // may not hold yet (it is adopted as tableId)
  int restoreId = -1;          // undelete: the creation number made again
  std::int64_t atTick = -1;    // a scheduled op: before step atTick
  int line = 0;                // where it was written, for reports
};

// Resolved ops, in the order they run, and the names they bring into the model.
struct MsdProgram {
  std::vector<MsdOp> ops;
  std::vector<std::string> names;  // moved into the live model by Apply (AdoptName)
  // Force tables read by Resolve (tabLink), which the live model adopts (AdoptTable): the
  // program keeps its reference, so it is freed where the program is, off the audio thread.
  std::vector<std::shared_ptr<const ForceTable>> tables;
  void Clear() {
    ops.clear();
    names.clear();
    tables.clear();
  }
};

enum class MsdResult : std::uint8_t {
  kApplied,
  kMissing,  // a named mass or link no longer exists
  kNoRoom,   // a creation beyond the reserved room, or a name that does not fit
  kRefused,  // a value the model refused (e.g. a mass outside the guard limit)
  kRestore,  // `restore`: the caller restores the model (it holds the state at load)
};

// What `get` answers, element by element (simulate writes them as CSV).
class MsdAnswerSink {
 public:
  virtual ~MsdAnswerSink() = default;
  // `op` is the answering op (a kInfo of links comes with selector kLinksPos); `id` and `name`
  // the element's, or -1 and "" for a statistic (kMean, kStd).
  virtual void Answer(const MsdOp& op, int id, const std::string& name, const double* values,
                      int count) = 0;
  // After the last Answer of one op that answers (get, the lists, infosL): a flat list ends.
  virtual void EndOp(const MsdOp&) {}
};

struct MsdCounters {
  std::uint64_t applied = 0, missing = 0, noRoom = 0, refused = 0;
  void Count(MsdResult r) {
    switch (r) {
      case MsdResult::kApplied:
      case MsdResult::kRestore:
        ++applied;
        break;
      case MsdResult::kMissing:
        ++missing;
        break;
      case MsdResult::kNoRoom:
        ++noRoom;
        break;
      case MsdResult::kRefused:
        ++refused;
        break;
    }
  }
};

// Appends `message` to `program`, resolved against `model` as it is now: every name and
// creation number it uses must exist, or ScriptError "FIELD: no mass is named 'x'". New
// element names are interned into `model` (which may allocate) and listed in program.names.
template <typename S>
void ResolveMsdMessage(Model<S>& model, const MsdMessage& message, MsdProgram& program);

// The creation numbers of the masses (links) `ref` names in `model` now, appended to `ids`
// in index order: the one resolver, also used by the scene loader. Throws ScriptError
// "FIELD: no mass is named 'x'".
template <typename S>
void ResolveIds(const Model<S>& model, const MsdRef& ref, bool links, const char* field,
                std::vector<int>& ids);

// Runs one op of `program`, whose names the model adopts (moved) and whose tables it adopts
// (a reference) for creations. `answers` may be null. kBang steps the model; kRestore is left to
// the caller.
template <typename S>
MsdResult ApplyMsdOp(Model<S>& model, const MsdOp& op, MsdProgram& program,
                     MsdAnswerSink* answers) noexcept;

// msd's echo of one element (infosL; the Pd objects' control outlet): a mass's MOBILE M
// x1..xN, a link's M1 M2 K D [v1..vN] [P [Lmin [Lmax]]] (its masses by creation number).
// Writes at most kMsdEchoValues values to `v` and returns their count.
inline constexpr int kMsdEchoValues = 2 * kMaxDims + 8;
template <typename S>
int MsdEchoValues(const Model<S>& model, bool link, int index, double* v) noexcept;

// Off the audio thread: grows the model's room (geometrically) so that `op` fits.
template <typename S>
void GrowFor(Model<S>& model, const MsdOp& op);

// Resolves and applies one message at once, at load or in a dry run (throws ScriptError
// for what Resolve refuses). `reset` does nothing here: at load the state is the state at load.
template <typename S>
MsdResult RunMsdMessage(Model<S>& model, const MsdMessage& message,
                        MsdAnswerSink* answers = nullptr);

}  // namespace msd
