// The panel's view of a scene (no SDL here, so it builds with or without GUI support).
#include <cstdio>

#include "app/gui/element_text.h"
#include "app/gui/window.h"
#include "engine/integrator_names.h"
#include "instruments/scene/scene.h"
#include "instruments/scene/scene_model.h"

namespace msd::gui {

namespace {

const char* ParamLabel(CcParam p) {
  switch (p) {
    case CcParam::kStiffness:
      return "K";
    case CcParam::kDamping:
      return "D";
    case CcParam::kRestLength:
      return "L0";
    case CcParam::kTonic:
      return "tonic";
  }
  return "?";
}

}  // namespace

WindowScene DescribeScene(const ScenePlayer& player, const Scene& scene, const std::string& name) {
  const SceneDef& def = scene.Def();
  WindowScene w;
  w.name = name;
  w.tickRate = player.TickRate();
  w.integrator = IntegratorLabel(def.integrator);
  if (def.substeps > 1) w.integrator += ", " + std::to_string(def.substeps) + " substeps";
  w.integratorKind = static_cast<int>(player.Integrator());
  w.substeps = player.Substeps();
  w.canSwitchIntegrator = player.CanSwitchIntegrator();
  w.linkGroups = player.LinkGroups();
  // A group whose file gave no rest_length: its real L0, the length at creation (the panel
  // showed 0.2 for it before).
  bool lengthAtCreation = false;
  for (const LinkGroup& g : w.linkGroups) lengthAtCreation |= !g.hasRestLength;
  if (lengthAtCreation) {
    const Model<double> model = BuildSceneModel<double>(def, def.integrator, def.substeps);
    for (LinkGroup& g : w.linkGroups)
      if (!g.hasRestLength && GroupRestLength(model, g.name) >= 0) {
        g.restLength = GroupRestLength(model, g.name);
        g.hasRestLength = true;
      }
  }
  for (const CcBinding& b : def.ccs) {
    char source[16];
    if (b.cc == kPitchBendCc)
      std::snprintf(source, sizeof source, "bend");
    else if (b.cc == kAftertouchCc)
      std::snprintf(source, sizeof source, "aftertouch");
    else
      std::snprintf(source, sizeof source, "CC %d", b.cc);
    char label[96];
    std::snprintf(label, sizeof label, "%s: %s %.3g..%.3g", source, ParamLabel(b.param), b.outMin,
                  b.outMax);
    w.ccs.push_back({b.cc, label});
  }
  for (const VoiceDef& v : def.voices)
    if (v.kind == VoiceKind::kScale) {
      w.hasTonic = true;
      w.tonic = v.tonic;
    }
  return w;
}

}  // namespace msd::gui
