// The model of a scene: its masses, links and walls, then its included msd script's
// load-time messages. Shared by the scene player and `msdsynth simulate`.
#pragma once

#include "engine/model.h"
#include "instruments/msd_script.h"
#include "instruments/scene.h"

namespace msd {

template <typename S>
Model<S> BuildSceneModel(const SceneDef& def, IntegratorKind integrator, int substeps) {
  Model<S> model(def.dims, integrator, substeps);
  model.Reserve(static_cast<int>(def.masses.size()), static_cast<int>(def.links.size()));
  for (const auto& m : def.masses) model.AddMass(m);
  for (const auto& l : def.links) model.AddLink(l);
  for (int a = 0; a < static_cast<int>(def.wallMin.size()); ++a) {
    model.SetWallMin(a, static_cast<S>(def.wallMin[a]));
    model.SetWallMax(a, static_cast<S>(def.wallMax[a]));
  }
  if (def.script) ApplyAtLoad(model, *def.script);
  for (const auto& m : def.hammerMasses) model.AddMass(m);  // strike hammers come last
  for (const auto& l : def.hammerLinks) model.AddLink(l);
  return model;
}

}  // namespace msd
