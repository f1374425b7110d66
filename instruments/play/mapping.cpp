#include "instruments/play/mapping.h"

#include <algorithm>
#include <cmath>

namespace msd {

void MapToVoices(const std::vector<MappingDef>& mappings, const Physics& physics, Voices& voices) {
  for (const MappingDef& m : mappings) {
    double x = physics.Read(m.source, m.mass, m.link, m.axis);
    if (m.absolute) x = std::abs(x);
    double t = std::clamp((x - m.inMin) / (m.inMax - m.inMin), 0.0, 1.0);
    if (m.curve != 1.0) t = std::pow(t, m.curve);
    const double y = m.outMin + t * (m.outMax - m.outMin);
    voices.SetTarget(m.target, m.voice, m.index, static_cast<float>(y));
  }
}

std::vector<float> ColourKeys(const SceneDef& def) {
  int maxIndex = 0, maxId = -1;
  for (const MappingDef& m : def.mappings) maxIndex = std::max(maxIndex, m.index);
  for (const MappingDef& m : def.mappings) maxId = std::max(maxId, m.mass);
  std::vector<float> colourById(static_cast<size_t>(maxId + 1), -1.0f);
  for (const MappingDef& m : def.mappings) {
    if (m.mass < 0) continue;
    const float key = maxIndex > 0 ? static_cast<float>(m.index) / maxIndex : 0.0f;
    float& c = colourById[static_cast<size_t>(m.mass)];
    c = c < 0 ? key : std::min(c, key);
  }
  return colourById;
}

std::vector<LinkGroup> LinkGroupsOf(const SceneDef& def) {
  std::vector<LinkGroup> groups;
  for (size_t l = 0; l < def.links.size(); ++l) {
    const LinkDef& d = def.links[l];
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const LinkGroup& g) { return g.name == d.name; });
    if (it == groups.end()) {
      LinkGroup g;
      static_cast<LinkParams&>(g) = d;  // the first link's parameters
      g.name = d.name;
      groups.push_back(g);
      it = groups.end() - 1;
    }
    it->links.push_back(static_cast<int>(l));
  }
  return groups;
}

}  // namespace msd
