// The model of a scene: its masses, links and walls, then its included msd script's
// load-time messages. Shared by the scene player and `msdsynth simulate`.
#pragma once

#include <algorithm>

#include "engine/model.h"
#include "instruments/scene/msd_script.h"
#include "instruments/scene/scene.h"

namespace msd {

// The scene's flock (instruments/scene/flock_generator.h): its birds' speeds, then the rule.
template <typename S>
void ApplyFlock(Model<S>& model, const FlockSceneDef& flock) {
  std::vector<int> birds;
  for (int id : flock.birds) birds.push_back(model.MassIndexOfId(id));
  const int dims = model.Dims();
  for (size_t i = 0; i < birds.size(); ++i)
    for (int a = 0; a < dims; ++a)
      model.SetSpeed(birds[i], a, static_cast<S>(flock.speeds[i * dims + a]));
  model.SetFlock(flock.rule, birds, flock.linkName);
}

// `spareMasses` and `spareLinks`: room reserved beyond the scene's own masses, links and
// hammers (the player's room for live creations), so that it is not reallocated later.
template <typename S>
Model<S> BuildSceneModel(const SceneDef& def, IntegratorKind integrator, int substeps,
                         int spareMasses = 0, int spareLinks = 0) {
  Model<S> model(def.dims, integrator, substeps);
  model.Reserve(static_cast<int>(def.masses.size() + def.hammerMasses.size()) + spareMasses,
                static_cast<int>(def.links.size() + def.hammerLinks.size()) + spareLinks);
  for (const auto& m : def.masses) {
    const int id = model.AddMass(m);
    for (int a = 0; a < static_cast<int>(m.speed.size()) && a < def.dims; ++a)
      model.SetSpeed(model.MassIndexOfId(id), a, static_cast<S>(m.speed[a]));
  }
  for (const auto& l : def.links) model.AddLink(l);
  for (const auto& p : def.proxies) {
    int masses[4];
    const int n = static_cast<int>(std::min<std::size_t>(p.masses.size(), 4));
    for (int i = 0; i < n; ++i)
      masses[i] = model.MassIndexOfId(p.masses[static_cast<std::size_t>(i)]);
    model.AddProxy(model.MassIndexOfId(p.proxy), masses, p.weights.data(),
                   static_cast<int>(p.masses.size()));
  }
  for (int a = 0; a < static_cast<int>(def.wallMin.size()); ++a) {
    model.SetWallMin(a, static_cast<S>(def.wallMin[a]));
    model.SetWallMax(a, static_cast<S>(def.wallMax[a]));
  }
  if (def.script) ApplyAtLoad(model, *def.script);
  for (const auto& m : def.hammerMasses) model.AddMass(m);  // strike hammers come last
  for (const auto& l : def.hammerLinks) model.AddLink(l);
  if (def.flock) ApplyFlock(model, *def.flock);
  return model;
}

}  // namespace msd
