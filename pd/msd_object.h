// The msd object of Pd (msd 0.09's [msd], [msd2D], [msd3D], [msdND N]) without Pd: one model
// of N dimensions that takes msd's messages (engine/msd_message.h) and says what its two
// outlets send. The left outlet answers (get, massesPosL, ...); the right one is msd's control
// outlet: the echo of every creation (Mass, Link, iLink, tLink, nLink, tabLink), of every
// deletion (Mass deleted, Link deleted), infosL, and Reset. pd/msd_pd.cpp binds it to Pd's
// atoms; everything runs on Pd's scheduler thread, as msd did (it may allocate: msd did).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model.h"
#include "engine/msd_message.h"
#include "engine/msd_program.h"

namespace msd::pd {

// One atom of an outlet message: a number (a Pd float) or a symbol.
struct OutAtom {
  bool isNumber = true;
  double number = 0;
  std::string symbol;
};

// What the object sends: outlet 0 (answers) or 1 (control), a selector and its atoms.
using OutFn = std::function<void(int outlet, const char* selector, std::span<const OutAtom>)>;

// msd's answers as outlet messages: one an element (get), one flat list (massesPosL...) at
// the op's end, infosL's echoes (Mass, Link) on outlet 1, the others on outlet 0.
class MsdOutletSink : public MsdAnswerSink {
 public:
  explicit MsdOutletSink(const OutFn& out) : out_(out) {}
  void Answer(const MsdOp& op, int id, const std::string& name, const double* v,
              int count) override;
  void EndOp(const MsdOp& op) override;

 private:
  const OutFn& out_;
  std::vector<OutAtom> list_;
};

class MsdObject {
 public:
  MsdObject(int dims, OutFn out);

  // One message to the object: msd's selector and its arguments. Throws ScriptError
  // ("FIELD: problem") for a message msd's language refuses; the model is then unchanged.
  void Message(std::string_view selector, std::span<const MsdArg> args);

  int Dims() const { return dims_; }
  const msd::Model<double>& ModelNow() const { return model_; }

 private:
  // The creation echo of a mass (Mass NO ID MOBILE M x1..xN) or a link (NO ID M1 M2 K D ...).
  void Echo(const char* selector, bool link, int index);
  std::vector<OutAtom> EchoAtoms(bool link, int index) const;
  void Reset();

  int dims_;
  OutFn out_;
  msd::Model<double> model_;
};

}  // namespace msd::pd
