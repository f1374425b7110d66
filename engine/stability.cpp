#include "engine/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/tuning.h"

namespace msd {

template <typename S>
std::vector<StabilityWarning> CheckStability(const Model<S>& model) {
  // Without links every margin is 0: nothing to check (a million free masses allocate nothing).
  if (model.LinkCount() == 0) return {};
  const int n = model.MassCount();
  std::vector<double> sumK(n, 0.0), sumD(n, 0.0);
  // Each mass's links, in link order, as one array of n + 1 offsets into one array of link
  // indices (two allocations, not one a mass).
  std::vector<int> first(static_cast<size_t>(n) + 1, 0);
  for (int l = 0; l < model.LinkCount(); ++l) {
    const double k = std::abs(static_cast<double>(model.Links().Stiffness(l)));
    const double d = std::abs(static_cast<double>(model.Links().Damping(l))) +
                     std::abs(static_cast<double>(model.Links().GroundDamping(l)));
    for (int m : {model.Links().Mass1(l), model.Links().Mass2(l)}) {
      sumK[m] += k;
      sumD[m] += d;
      ++first[static_cast<size_t>(m) + 1];
    }
  }
  for (int m = 0; m < n; ++m) first[m + 1] += first[m];
  std::vector<int> links(static_cast<size_t>(first[n]));
  {
    std::vector<int> next(first.begin(), first.end() - 1);
    for (int l = 0; l < model.LinkCount(); ++l)
      for (int m : {model.Links().Mass1(l), model.Links().Mass2(l)}) links[next[m]++] = l;
  }
  std::vector<StabilityWarning> out;
  for (int m = 0; m < n; ++m) {
    if (!model.Masses().IsMobile(m)) continue;
    const double mass = model.Masses().Mass(m);
    const double margin = (sumK[m] + 2.0 * sumD[m]) / mass;
    if (margin < 4.0) continue;
    std::ostringstream text;
    text << "mass " << model.Masses().Id(m);
    if (!model.Directory().MassName(m).empty())
      text << " '" << model.Directory().MassName(m) << "'";
    text << " is unstable: sum(K)/M + 2 sum(D)/M = " << margin << " >= 4 (links";
    for (int i = first[m]; i < first[m + 1]; ++i) {
      const int l = links[i];
      text << ' ' << model.Links().Id(l);
      if (!model.Directory().LinkName(l).empty())
        text << " '" << model.Directory().LinkName(l) << "'";
    }
    text << "); raise the tick rate or M, or lower K or D";
    out.push_back({m, margin, text.str()});
  }
  return out;
}

namespace {

struct GroupTally {
  std::string name;
  std::vector<int> links;
  double largestScale = std::numeric_limits<double>::infinity();  // of the group's K
  int unstable = 0;
  int firstUnstable = -1;  // mass index
  double worstMargin = 0;
};

}  // namespace

template <typename S>
std::vector<std::string> SummariseStability(const Model<S>& model, double tickRate) {
  if (CheckStability(model).empty()) return {};
  const int n = model.MassCount();
  // Each mass's margin ΣK/M + 2ΣD/M, as CheckStability sums it.
  std::vector<double> margin(n, 0.0);
  for (int l = 0; l < model.LinkCount(); ++l) {
    const double k = std::abs(static_cast<double>(model.Links().Stiffness(l)));
    const double d = std::abs(static_cast<double>(model.Links().Damping(l))) +
                     std::abs(static_cast<double>(model.Links().GroundDamping(l)));
    for (int m : {model.Links().Mass1(l), model.Links().Mass2(l)})
      margin[m] += (k + 2.0 * d) / model.Masses().Mass(m);
  }
  std::vector<GroupTally> groups;
  for (int l = 0; l < model.LinkCount(); ++l) {
    const std::string& name = model.Directory().LinkName(l);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const GroupTally& g) { return g.name == name; });
    if (it == groups.end()) it = groups.insert(groups.end(), GroupTally{name, {}});
    it->links.push_back(l);
  }
  std::vector<double> groupK(n);
  for (GroupTally& g : groups) {
    // Each mass's share of the group's K: ΣK_g/M.
    std::fill(groupK.begin(), groupK.end(), 0.0);
    for (int l : g.links) {
      const double k = std::abs(static_cast<double>(model.Links().Stiffness(l)));
      for (int m : {model.Links().Mass1(l), model.Links().Mass2(l)})
        groupK[m] += k / model.Masses().Mass(m);
    }
    for (int m = 0; m < n; ++m) {
      if (!model.Masses().IsMobile(m) || groupK[m] == 0.0) continue;
      g.largestScale = std::min(g.largestScale, (4.0 - (margin[m] - groupK[m])) / groupK[m]);
      if (margin[m] < 4.0) continue;
      ++g.unstable;
      if (g.firstUnstable < 0) g.firstUnstable = m;
      g.worstMargin = std::max(g.worstMargin, margin[m]);
    }
  }
  std::vector<std::string> out;
  for (const GroupTally& g : groups) {
    if (g.unstable == 0) continue;
    const int m = g.firstUnstable;
    double k = 0;  // the group's largest K
    for (int l : g.links)
      k = std::max(k, std::abs(static_cast<double>(model.Links().Stiffness(l))));
    std::ostringstream text;
    text << "links " << (g.name.empty() ? "without a name" : "'" + g.name + "'") << " ("
         << g.links.size() << "): " << g.unstable << (g.unstable == 1 ? " mass is" : " masses are")
         << " unstable (first: mass " << model.Masses().Id(m);
    if (!model.Directory().MassName(m).empty())
      text << " '" << model.Directory().MassName(m) << "'";
    text << ", sum(K)/M + 2 sum(D)/M up to " << g.worstMargin << " >= 4); ";
    if (g.largestScale <= 0.0) {
      text << "no stiffness is stable: the other links and the damping reach 4 alone";
    } else {
      const double stable = k * g.largestScale;
      text << "stable below stiffness " << stable << " (now " << k << ")";
      if (tickRate > 0 && stable < 4.0 * model.Masses().Mass(m))
        text << ", frequency_hz "
             << tuning::FrequencyForStiffness(stable, model.Masses().Mass(m), tickRate) << " at "
             << tickRate << " ticks/s for M = " << model.Masses().Mass(m);
    }
    text << "; raise the tick rate or M, or lower K or D";
    out.push_back(text.str());
  }
  return out;
}

template std::vector<StabilityWarning> CheckStability(const Model<float>&);
template std::vector<StabilityWarning> CheckStability(const Model<double>&);
template std::vector<std::string> SummariseStability(const Model<float>&, double);
template std::vector<std::string> SummariseStability(const Model<double>&, double);

}  // namespace msd
