// The window as an editor (docs/editor.md): in edit mode the left button adds a mass on empty
// space, links two masses by a drag from one to the other, selects a mass or a link by a
// click and masses and links by a box; the panel's Editor section sets M K D L0 Pow Lmin Lmax
// of the selection, fixes and unfixes, deletes, undoes, redoes and saves. Every edit is a
// step of instruments/edit/model_editor.h, whose typed msd messages go to the live model through
// the session's CommandGate (instruments/edit/command_gate.h), as `edit` and OSC do. Main thread
// only.
#pragma once

#include <imgui.h>

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/model_view.h"
#include "app/gui/sdl_surface.h"
#include "app/gui/window.h"
#include "instruments/edit/command_gate.h"
#include "instruments/edit/model_editor.h"
#include "instruments/play/scene_player.h"
#include "instruments/play/scene_snapshot.h"
#include "instruments/scene/scene.h"

namespace msd::gui {

class Editor {
 public:
  void Setup(const EditorSetup& setup);  // a new scene: a new document and history
  bool Active() const { return model_ != nullptr && editing_; }
  bool Available() const { return model_ != nullptr; }
  // One frame of edit-mode mouse and keys over the plot; sends what is due to the live model.
  void Update(const SceneSnapshot& s, const ModelView& view, PointerState& pointer,
              CommandGate& gate);
  void Draw(const SceneSnapshot& s, const ModelView& view) const;  // selection, drag, box
  void DrawPanel();  // the panel's Editor section (inside the panel's window)
  const std::vector<WidgetSpot>& Spots() const { return spots_; }
  // The document as edited (null before Setup): the panel's link-group counts.
  const Model<double>* Document() const;

 private:
  enum class Drag { kNone, kFromMass, kBox };
  void Apply(ModelEditor::Messages messages);
  void Flush(CommandGate& gate);
  void Save();
  void LoadFields();
  int MassAt(const SceneSnapshot& s, const ModelView& view, ImVec2 at) const;
  int LinkAt(const SceneSnapshot& s, const ModelView& view, ImVec2 at) const;
  void Spot(const char* name, float x, float y);
  template <typename F>
  void Try(F&& f);

  std::unique_ptr<ModelEditor> model_;
  EditorSetup setup_;
  bool editing_ = false;
  std::deque<MsdMessage> outbox_;
  EditSelection selection_;
  Drag drag_ = Drag::kNone;
  ImVec2 dragFrom_{0, 0};
  int dragMass_ = -1;
  int kind_ = 0;
  double newM_ = 1, newK_ = 0.01, newD_ = 0.001;
  double snap_ = 0.05;    // model units; 0: off
  char table_[512] = {};  // link kind table: the file of its force table
  double fields_[7] = {};
  std::string status_;
  std::uint64_t dropped_ = 0;
  std::vector<WidgetSpot> spots_;
};

}  // namespace msd::gui
