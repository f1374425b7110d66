// The editor's model (the window's `--gui` editing, docs/editor.md): a document copy of the
// scene's model that every mouse edit changes through the typed msd vocabulary
// (engine/msd_message.h), the same messages as `edit` and OSC, with an undo stack of typed
// steps and their inverses, unlimited for the session. Each edit returns the messages it ran
// on the document, in order, for the caller to run on the live model (ScenePlayer::
// PrepareMessage). Off the audio thread; edits that are refused throw ScriptError and leave
// the document as it was.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/msd_message.h"

namespace msd {

// The link kinds the editor creates, each an msd creation verb and kind (`sLink` and `tabLink`
// are the verb of `link` with kind series and table, engine/msd_message.h).
struct LinkKindChoice {
  const char* label;
  MsdVerb verb;
  LinkKind kind;
};
inline constexpr LinkKindChoice kEditorLinkKinds[] = {
    {"plain", MsdVerb::kLink, LinkKind::kPlain},
    {"tangential", MsdVerb::kTangentialLink, LinkKind::kTangential},
    {"normal", MsdVerb::kNormalLink, LinkKind::kNormal},
    {"series", MsdVerb::kLink, LinkKind::kSeries},
    {"table", MsdVerb::kLink, LinkKind::kTable},
};

// What the panel sets on the selection: M on masses, the rest on links.
enum class EditParam { kM, kK, kD, kL0, kPow, kLmin, kLmax };
inline constexpr const char* kEditParamLabels[] = {"M", "K", "D", "L0", "Pow", "Lmin", "Lmax"};

// Masses and links by creation number in the document (the live model's numbers too).
struct EditSelection {
  std::vector<int> masses, links;
  bool Empty() const { return masses.empty() && links.empty(); }
};

class ModelEditor {
 public:
  using Messages = std::vector<MsdMessage>;
  explicit ModelEditor(Model<double> document);

  const Model<double>& Document() const { return doc_; }

  // A mass at `position` (dims values). Returns its messages; NewMass() is its number.
  Messages AddMass(std::span<const double> position, double mass, bool mobile);
  // A link from mass1 to mass2 (creation numbers) of `kind`; oriented kinds (tangential,
  // normal) take the vector from mass1 to mass2. L0 is set to the document's length at creation
  // (setL), so the live model agrees with the document even if its masses have moved. A table
  // link reads its force table from the file `table` (a `tabLink` message).
  Messages AddLink(int mass1, int mass2, const LinkKindChoice& kind, double stiffness,
                   double damping, const std::string& table = {});
  // Deletes the selected links and masses with every link on them. Its undo makes them again
  // with their creation numbers at their places (`undelete`): the model is as it was, in the
  // same order, and so are the live model's references to them.
  Messages Delete(const EditSelection& selection);
  // Sets `param` on the selection's masses (M) or links (the others). Throws for a bad value.
  Messages Set(const EditSelection& selection, EditParam param, double value);
  Messages SetFixed(const EditSelection& selection, bool fixed);
  Messages Undo();  // empty when there is nothing to undo
  Messages Redo();
  std::size_t UndoSteps() const { return done_.size(); }
  std::size_t RedoSteps() const { return undone_.size(); }
  int NewMass() const { return newMass_; }  // the creation number of the last mass made

 private:
  // One message; its elements named by editor handles, which survive deletion and re-creation
  // (a re-created element gets a new creation number).
  struct Action {
    MsdMessage message;
    int target = -1, second = -1;  // handles: masses, or a link (targetIsLink)
    bool targetIsLink = false;
    int creates = -1;  // the handle of the mass or link it creates
  };
  struct Step {
    std::vector<Action> forward, backward;
  };
  Messages Run(const std::vector<Action>& actions);
  Messages Record(Step step);
  int MassHandle(int id);
  int LinkHandle(int id);
  // The actions that make link index `l` again as it is now (creation, setL, setD2).
  void Recreate(int linkIndex, std::vector<Action>& out);
  Action SetAction(MsdVerb verb, int handle, bool link, double value) const;

  Model<double> doc_;
  std::vector<int> massId_, linkId_;  // handle -> creation number (-1 while deleted)
  // handle -> the creation number it had before it was deleted (-1: none yet); a redo or an
  // undo that makes it again gives it that number back (`undelete`).
  std::vector<int> massFormer_, linkFormer_;
  std::vector<Step> done_, undone_;
  int newMass_ = -1;
};

}  // namespace msd
