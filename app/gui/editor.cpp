#include "app/gui/editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/element_text.h"
#include "instruments/scene/scene_model.h"
#include "instruments/scene/scene_writer.h"

namespace msd::gui {

namespace {

constexpr ImU32 kSelected = IM_COL32(255, 210, 60, 255);
constexpr float kClickSlop = 4;  // pixels a click may move and stay a click
constexpr double kSteps[7] = {0.1, 0.01, 0.001, 0.01, 0.1, 0.01, 0.1};

float SegmentDistance(ImVec2 p, ImVec2 a, ImVec2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  float t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

bool Has(const std::vector<int>& v, int id) {
  return std::find(v.begin(), v.end(), id) != v.end();
}

}  // namespace

void Editor::Setup(const EditorSetup& setup) {
  setup_ = setup;
  const SceneDef& def = setup.scene->Def();
  model_ =
      std::make_unique<ModelEditor>(BuildSceneModel<double>(def, def.integrator, def.substeps));
  editing_ = setup.startEditing;
  outbox_.clear();
  selection_ = {};
  drag_ = Drag::kNone;
  status_.clear();
  // A table link's file: the scene's first table's, until one is typed in the panel.
  table_[0] = 0;
  const Model<double>& d = model_->Document();
  for (int l = 0; l < d.LinkCount(); ++l)
    if (const ForceTable* t = d.Table(l); t && !t->Source().empty()) {
      std::snprintf(table_, sizeof table_, "%s", t->Source().c_str());
      break;
    }
}

template <typename F>
void Editor::Try(F&& f) {
  try {
    Apply(f());
  } catch (const std::exception& e) {
    status_ = e.what();
  }
}

void Editor::Apply(ModelEditor::Messages messages) {
  for (MsdMessage& m : messages) outbox_.push_back(std::move(m));
  // The selection keeps only what still exists.
  const Model<double>& d = model_->Document();
  std::erase_if(selection_.masses, [&](int id) { return d.MassIndexOfId(id) < 0; });
  std::erase_if(selection_.links, [&](int id) { return d.LinkIndexOfId(id) < 0; });
  LoadFields();
}

// The messages to the live model, in order, through the gate (prepared, posted, or taken
// back); a full queue waits for the next frame. The editor builds the model the user asks
// for: its edits are counted into the tick budget's size, never refused for it.
void Editor::Flush(CommandGate& gate) {
  gate.Player().CollectEdits();
  while (!outbox_.empty()) {
    try {
      if (gate.Message(outbox_.front(), -1, false) == CommandGate::kQueueFull) {
        ++dropped_;
        return;
      }
    } catch (const ScriptError& err) {
      if (std::string(err.what()).rfind("edit: queue:", 0) == 0) return;
      status_ = std::string("live model: ") + err.what();
    }
    outbox_.pop_front();
  }
}

void Editor::Save() {
  if (setup_.savePath.empty()) {
    status_ = "no --save PATH";
    return;
  }
  try {
    SaveEditedScene(setup_.scene->Def(), model_->Document(), setup_.savePath, setup_.saveOver);
    status_ = "saved " + setup_.savePath;
    std::fprintf(stderr, "msdsynth: gui: saved %s (%d masses, %d links)\n", setup_.savePath.c_str(),
                 model_->Document().MassCount(), model_->Document().LinkCount());
  } catch (const std::exception& e) {
    status_ = e.what();
    std::fprintf(stderr, "msdsynth: gui: save: %s\n", e.what());
  }
}

const Model<double>* Editor::Document() const {
  return model_ ? &model_->Document() : nullptr;
}

void Editor::LoadFields() {
  const Model<double>& d = model_->Document();
  if (!selection_.masses.empty()) fields_[0] = d.Mass(d.MassIndexOfId(selection_.masses[0]));
  if (!selection_.links.empty()) {
    const int l = d.LinkIndexOfId(selection_.links[0]);
    const double v[6] = {d.Stiffness(l), d.Damping(l),   d.RestLength(l),
                         d.Power(l),     d.MinLength(l), d.MaxLength(l)};
    for (int i = 0; i < 6; ++i) fields_[i + 1] = v[i];
  }
}

int Editor::MassAt(const SceneSnapshot& s, const ModelView& view, ImVec2 at) const {
  int best = -1;
  float bestD = view.MassRadius() + 5;
  for (int m = 0; m < s.massCount; ++m) {
    const ScreenPoint p = view.Project(s, m);
    const float d = std::hypot(p.x - at.x, p.y - at.y);
    if (d < bestD) bestD = d, best = s.massId[m];
  }
  return best;
}

// A link by its index in the snapshot, which is the document's order (both apply the same
// creations and deletions): its creation number, from the document.
int Editor::LinkAt(const SceneSnapshot& s, const ModelView& view, ImVec2 at) const {
  const Model<double>& d = model_->Document();
  int best = -1;
  float bestD = 5;
  for (int l = 0; l < s.linkCount && l < d.LinkCount(); ++l) {
    const ScreenPoint a = view.Project(s, s.linkMass[2 * l]);
    const ScreenPoint b = view.Project(s, s.linkMass[2 * l + 1]);
    const float dist = SegmentDistance(at, {a.x, a.y}, {b.x, b.y});
    if (dist < bestD) bestD = dist, best = d.LinkId(l);
  }
  return best;
}

void Editor::Update(const SceneSnapshot& s, const ModelView& view, PointerState& p,
                    CommandGate& gate) {
  if (!model_) return;
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput) {
    if (p.keyUndo) Try([&] { return model_->Undo(); });
    if (p.keyRedo) Try([&] { return model_->Redo(); });
    if (p.keyDelete) Try([&] { return model_->Delete(selection_); });
    if (p.keySave) Save();
  }
  p.keyUndo = p.keyRedo = p.keyDelete = p.keySave = false;
  if (editing_) {
    const ModelView::Rect plot = view.Plot();
    const ImVec2 at = p.at;
    const bool pressOverPanel = p.pressedAt.x >= plot.x + plot.w || io.WantCaptureMouse;
    if (p.pressed && !pressOverPanel) {
      dragFrom_ = p.pressedAt;
      dragMass_ = MassAt(s, view, p.pressedAt);
      drag_ = dragMass_ >= 0 ? Drag::kFromMass : Drag::kBox;
    }
    p.pressed = false;
    if (drag_ != Drag::kNone && !p.leftDown) {
      const bool click = std::hypot(at.x - dragFrom_.x, at.y - dragFrom_.y) < kClickSlop;
      const bool add = io.KeyCtrl || io.KeyShift;
      if (drag_ == Drag::kFromMass) {
        const int to = MassAt(s, view, at);
        if (click || to == dragMass_) {
          if (!add) selection_ = {};
          if (!Has(selection_.masses, dragMass_)) selection_.masses.push_back(dragMass_);
          LoadFields();
        } else if (to >= 0) {
          Try([&] {
            return model_->AddLink(dragMass_, to, kEditorLinkKinds[kind_], newK_, newD_, table_);
          });
        }
      } else if (click) {
        const int link = LinkAt(s, view, at);
        if (link >= 0) {
          if (!add) selection_ = {};
          if (!Has(selection_.links, link)) selection_.links.push_back(link);
          LoadFields();
        } else {
          float point[3];
          std::int8_t axes[3];
          view.Unproject(at.x, at.y, 0, point, axes);  // 3-D: the plane through the centre
          std::vector<double> x(static_cast<std::size_t>(s.dims), 0.0);
          for (int i = 0; i < 3; ++i) {
            if (axes[i] < 0) continue;
            double v = point[i];
            // On the grid, as the decimal a user reads: n / 20 for a snap of 0.05.
            const double per = std::round(1 / snap_);
            if (snap_ > 0 && std::abs(per * snap_ - 1) < 1e-9)
              v = std::round(v * per) / per;
            else if (snap_ > 0)
              v = std::round(v / snap_) * snap_;
            x[axes[i]] = v + 0.0;  // -0 as 0
          }
          selection_ = {};
          Try([&] { return model_->AddMass(x, newM_, true); });
        }
      } else {  // a box: the masses inside it and the links with both ends inside
        const float x0 = std::min(at.x, dragFrom_.x), x1 = std::max(at.x, dragFrom_.x);
        const float y0 = std::min(at.y, dragFrom_.y), y1 = std::max(at.y, dragFrom_.y);
        if (!add) selection_ = {};
        std::vector<char> inside(static_cast<std::size_t>(s.massCount), 0);
        for (int m = 0; m < s.massCount; ++m) {
          const ScreenPoint q = view.Project(s, m);
          inside[m] = q.x >= x0 && q.x <= x1 && q.y >= y0 && q.y <= y1;
          if (inside[m] && !Has(selection_.masses, s.massId[m]))
            selection_.masses.push_back(s.massId[m]);
        }
        const Model<double>& d = model_->Document();
        for (int l = 0; l < s.linkCount && l < d.LinkCount(); ++l)
          if (inside[s.linkMass[2 * l]] && inside[s.linkMass[2 * l + 1]] &&
              !Has(selection_.links, d.LinkId(l)))
            selection_.links.push_back(d.LinkId(l));
        LoadFields();
      }
      drag_ = Drag::kNone;
    }
  }
  Flush(gate);
}

void Editor::Draw(const SceneSnapshot& s, const ModelView& view) const {
  if (!model_) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const Model<double>& d = model_->Document();
  const float r = view.MassRadius();
  for (int l = 0; l < s.linkCount && l < d.LinkCount(); ++l) {
    if (!Has(selection_.links, d.LinkId(l))) continue;
    const ScreenPoint a = view.Project(s, s.linkMass[2 * l]);
    const ScreenPoint b = view.Project(s, s.linkMass[2 * l + 1]);
    dl->AddLine({a.x, a.y}, {b.x, b.y}, kSelected, 3.5f);
  }
  for (int m = 0; m < s.massCount; ++m) {
    if (!Has(selection_.masses, s.massId[m])) continue;
    const ScreenPoint p = view.Project(s, m);
    dl->AddCircle({p.x, p.y}, r + 3, kSelected, 20, 2.0f);
  }
  // Hover: the creation number and name a save and an msd message use.
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse && drag_ == Drag::kNone) {
    const int mass = MassAt(s, view, io.MousePos);
    const int link = mass < 0 ? LinkAt(s, view, io.MousePos) : -1;
    const std::string text = mass >= 0 ? MassLabel(d, mass) : link >= 0 ? LinkLabel(d, link) : "";
    if (!text.empty()) ImGui::SetTooltip("%s", text.c_str());
  }
  if (!editing_ || drag_ == Drag::kNone) return;
  const ImVec2 at = io.MousePos;
  if (drag_ == Drag::kFromMass)
    dl->AddLine(dragFrom_, at, kSelected, 1.5f);
  else
    dl->AddRect(dragFrom_, at, kSelected);
}

void Editor::Spot(const char* name, float x, float y) {
  for (WidgetSpot& w : spots_)
    if (w.name == name) {
      w.x = x;
      w.y = y;
      return;
    }
  spots_.push_back({name, x, y});
}

void Editor::DrawPanel() {
  // Open from the start when editing was asked for (--new, --save); else folded, one line.
  if (!model_ ||
      !ImGui::CollapsingHeader("Editor", setup_.startEditing ? ImGuiTreeNodeFlags_DefaultOpen : 0))
    return;
  const auto spot = [this](const char* name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    Spot(name, 0.5f * (a.x + b.x), 0.5f * (a.y + b.y));
  };
  int mode = editing_ ? 1 : 0;
  ImGui::RadioButton("grab", &mode, 0);
  spot("grab");
  ImGui::SameLine();
  ImGui::RadioButton("edit", &mode, 1);
  spot("edit");
  editing_ = mode == 1;
  // The kinds as a combo whose items say where they are (the Xvfb test clicks them).
  const ImVec2 comboAt = ImGui::GetCursorScreenPos();
  Spot("kind", comboAt.x + 0.5f * ImGui::CalcItemWidth(),
       comboAt.y + 0.5f * ImGui::GetFrameHeight());
  if (ImGui::BeginCombo("link kind", kEditorLinkKinds[kind_].label)) {
    for (int i = 0; i < static_cast<int>(std::size(kEditorLinkKinds)); ++i) {
      if (ImGui::Selectable(kEditorLinkKinds[i].label, i == kind_)) kind_ = i;
      spot((std::string("kind.") + kEditorLinkKinds[i].label).c_str());
    }
    ImGui::EndCombo();
  }
  if (kEditorLinkKinds[kind_].kind == LinkKind::kTable) {
    ImGui::InputText("table", table_, sizeof table_);
    spot("table");
  }
  ImGui::InputDouble("new M", &newM_, 0.1, 1.0, "%.6g");
  ImGui::InputDouble("new K", &newK_, 0.01, 0.1, "%.6g");
  ImGui::InputDouble("new D", &newD_, 0.001, 0.01, "%.6g");
  ImGui::InputDouble("snap", &snap_, 0.01, 0.1, "%.4g");
  snap_ = std::clamp(snap_, 0.0, 10.0);
  ImGui::Text("selected: %zu masses, %zu links", selection_.masses.size(), selection_.links.size());
  ImGui::TextWrapped(
      "%s", SelectionText(model_->Document(), selection_.masses, selection_.links).c_str());
  if (selection_.links.size() == 1)
    ImGui::TextWrapped("%s", LinkLabel(model_->Document(), selection_.links[0]).c_str());
  for (int i = 0; i < 7; ++i) {
    const bool onMass = i == 0;
    if (onMass ? selection_.masses.empty() : selection_.links.empty()) continue;
    const float width = ImGui::CalcItemWidth();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetFrameHeight();
    if (ImGui::InputDouble(kEditParamLabels[i], &fields_[i], kSteps[i], 10 * kSteps[i], "%.6g",
                           ImGuiInputTextFlags_EnterReturnsTrue)) {
      const double v = fields_[i];
      Try([&] { return model_->Set(selection_, static_cast<EditParam>(i), v); });
    }
    // The step buttons sit at the right end of the field: "-" then "+".
    const std::string name = kEditParamLabels[i];
    Spot((name + ".field").c_str(), at.x + 0.3f * width, at.y + 0.5f * h);
    Spot((name + ".plus").c_str(), at.x + width - 0.5f * h, at.y + 0.5f * h);
    Spot((name + ".minus").c_str(), at.x + width - 1.5f * h - ImGui::GetStyle().ItemInnerSpacing.x,
         at.y + 0.5f * h);
  }
  if (ImGui::Button("Fix")) Try([&] { return model_->SetFixed(selection_, true); });
  spot("fix");
  ImGui::SameLine();
  if (ImGui::Button("Unfix")) Try([&] { return model_->SetFixed(selection_, false); });
  spot("unfix");
  ImGui::SameLine();
  if (ImGui::Button("Delete")) Try([&] { return model_->Delete(selection_); });
  spot("delete");
  if (ImGui::Button("Undo")) Try([&] { return model_->Undo(); });
  spot("undo");
  ImGui::SameLine();
  if (ImGui::Button("Redo")) Try([&] { return model_->Redo(); });
  spot("redo");
  ImGui::SameLine();
  if (ImGui::Button("Save")) Save();
  spot("save");
  ImGui::Text("undo %zu, redo %zu%s", model_->UndoSteps(), model_->RedoSteps(),
              setup_.savePath.empty() ? "" : "");
  if (!setup_.savePath.empty()) ImGui::TextWrapped("save to %s", setup_.savePath.c_str());
  if (dropped_) ImGui::Text("edits dropped (queue full): %llu", (unsigned long long)dropped_);
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
}

}  // namespace msd::gui
