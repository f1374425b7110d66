#include "app/gui/panel.h"

#include <imgui.h>

#include <algorithm>

#include "app/gui/editor.h"
#include "app/gui/element_text.h"
#include "engine/integrator_names.h"
#include "instruments/scene/scene.h"

namespace msd::gui {

void Panel::SetScene(const WindowScene& sc) {
  scene_ = sc;
  groupValues_.clear();
  groupInit_.clear();
  for (const LinkGroup& g : scene_.linkGroups) {
    std::array<float, 3> v = {static_cast<float>(g.stiffness), static_cast<float>(g.damping),
                              static_cast<float>(g.hasRestLength ? g.restLength : 0.2)};
    groupValues_.push_back(v);
    groupInit_.push_back(v);
  }
  ccValues_.assign(scene_.ccs.size(), 64);
  tonic_ = scene_.tonic;
  tickRate_ = static_cast<float>(scene_.tickRate);
  integrator_ = scene_.integratorKind;
  substeps_ = scene_.substeps;
}

// The model's clock and scheme (SceneCommand::SetTickRate, SetIntegrator): the model's time is
// its ticks, so the tick rate speeds the whole instrument up or down.
void Panel::TickControls(const Post& post) {
  if (ImGui::SliderFloat("tick Hz", &tickRate_, 10.0f, 4000.0f, "%.0f",
                         ImGuiSliderFlags_Logarithmic))
    post(SceneCommand::SetTickRate{tickRate_});
  if (!scene_.canSwitchIntegrator) {  // too large to switch without allocating
    ImGui::Text("integrator %s", scene_.integrator.c_str());
    return;
  }
  bool changed = ImGui::Combo("integrator", &integrator_, kIntegratorLabels.data(),
                              static_cast<int>(kIntegratorLabels.size()));  // IntegratorKind order
  changed |= ImGui::SliderInt("substeps", &substeps_, 1, 8);
  if (changed)
    post(SceneCommand::SetIntegrator{static_cast<IntegratorKind>(integrator_), substeps_});
}

void Panel::Draw(const SceneSnapshot& s, const host::EngineStatus& st, ModelView& view, int w,
                 int h, double fps, std::uint64_t droppedCommands, const Post& post,
                 Editor* editor) {
  ImGui::SetNextWindowPos({static_cast<float>(w) - kPanelWidth, 0});
  ImGui::SetNextWindowSize({kPanelWidth, static_cast<float>(h)});
  ImGui::Begin("msdsynth", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("%s: %d-D, %d masses, %d links", scene_.name.c_str(), s.dims, s.massCount,
              s.linkCount);
  if (editor) editor->DrawPanel();
  TickControls(post);
  ImGui::Text("t = %.2f s   display %.0f fps", s.Seconds(), fps);
  ImGui::Text("cpu %.1f%% (max %.1f%%)  xruns %llu", 100 * st.cpuLoadAvg, 100 * st.cpuLoadMax,
              static_cast<unsigned long long>(st.xruns));
  if (droppedCommands) ImGui::Text("commands dropped: %llu", (unsigned long long)droppedCommands);
  if (view.Dims() == 3) {
    ImGui::SliderFloat("yaw", &view.yaw, -3.14f, 3.14f);
    ImGui::SliderFloat("pitch", &view.pitch, -1.5f, 1.5f);
  }
  if (view.Dims() > 3) {
    ImGui::SliderInt("axis x", &view.axisX, 0, view.Dims() - 1);
    ImGui::SliderInt("axis y", &view.axisY, 0, view.Dims() - 1);
  }
  ImGui::SliderFloat("zoom", &view.zoom, 0.1f, 10.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  if (!scene_.linkGroups.empty() &&
      ImGui::CollapsingHeader("Link groups", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (std::size_t g = 0; g < scene_.linkGroups.size(); ++g) {
      ImGui::PushID(static_cast<int>(g));
      // The count as the model is now: deletions in the editor take links out of the group.
      const Model<double>* doc = editor ? editor->Document() : nullptr;
      const std::size_t count =
          doc ? static_cast<std::size_t>(GroupLinkCount(*doc, scene_.linkGroups[g].name))
              : scene_.linkGroups[g].links.size();
      ImGui::Text("%s (%zu links)", scene_.linkGroups[g].name.c_str(), count);
      float* v = groupValues_[g].data();
      const float* init = groupInit_[g].data();
      static const char* kNames[3] = {"K", "D", "L0"};
      for (int p = 0; p < 3; ++p) {
        const float hi = std::max(4.0f * init[p], p == 2 ? 1.0f : 1e-3f);
        if (ImGui::SliderFloat(kNames[p], &v[p], 0.0f, hi, "%.4g"))  // CcParam K, D, L0 in turn
          post(SceneCommand::SetLinkGroup{static_cast<int>(g), static_cast<CcParam>(p), v[p]});
      }
      ImGui::PopID();
    }
  }
  if ((scene_.hasTonic || !scene_.ccs.empty()) &&
      ImGui::CollapsingHeader("Controls", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (scene_.hasTonic && ImGui::SliderFloat("tonic (MIDI)", &tonic_, 24.0f, 96.0f, "%.1f"))
      post(SceneCommand::SetTonic{tonic_});
    for (std::size_t i = 0; i < scene_.ccs.size(); ++i) {
      ImGui::PushID(1000 + static_cast<int>(i));
      if (ImGui::SliderInt(scene_.ccs[i].label.c_str(), &ccValues_[i], 0, 127))
        post(SceneCommand::ControlChange{scene_.ccs[i].cc, static_cast<float>(ccValues_[i])});
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader("Descriptors (5.2)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("axis   mean x   std x   mean v   std v");
    for (int a = 0; a < s.dims && a < 13; ++a)
      ImGui::Text("%2d  %+7.3f  %6.3f  %+7.4f  %6.4f", a + 1, s.meanPosition[a], s.stdPosition[a],
                  s.meanSpeed[a], s.stdSpeed[a]);
    ImGui::Text("links: mean L %.3f, std L %.3f", s.meanLength, s.stdLength);
  }
  if (editor && editor->Active())
    ImGui::TextWrapped(
        "Edit: click empty space for a mass, drag mass to mass for a link, click "
        "or box to select; Delete, Ctrl-Z, Ctrl-Y, Ctrl-S.");
  else
    ImGui::TextWrapped("Left: grab, drag, throw a mass. Wheel: zoom.%s",
                       view.Dims() == 3 ? " Right drag: turn." : "");
  ImGui::End();
}

}  // namespace msd::gui
