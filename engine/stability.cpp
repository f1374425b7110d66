#include "engine/stability.h"

#include <cmath>
#include <sstream>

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
    const double k = std::abs(static_cast<double>(model.Stiffness(l)));
    const double d = std::abs(static_cast<double>(model.Damping(l))) +
                     std::abs(static_cast<double>(model.GroundDamping(l)));
    for (int m : {model.LinkMass1(l), model.LinkMass2(l)}) {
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
      for (int m : {model.LinkMass1(l), model.LinkMass2(l)}) links[next[m]++] = l;
  }
  std::vector<StabilityWarning> out;
  for (int m = 0; m < n; ++m) {
    if (!model.IsMobile(m)) continue;
    const double mass = model.Mass(m);
    const double margin = (sumK[m] + 2.0 * sumD[m]) / mass;
    if (margin < 4.0) continue;
    std::ostringstream text;
    text << "mass " << model.MassId(m);
    if (!model.MassName(m).empty()) text << " '" << model.MassName(m) << "'";
    text << " is unstable: sum(K)/M + 2 sum(D)/M = " << margin << " >= 4 (links";
    for (int i = first[m]; i < first[m + 1]; ++i) {
      const int l = links[i];
      text << ' ' << model.LinkId(l);
      if (!model.LinkName(l).empty()) text << " '" << model.LinkName(l) << "'";
    }
    text << "); raise the tick rate or M, or lower K or D";
    out.push_back({m, margin, text.str()});
  }
  return out;
}

template std::vector<StabilityWarning> CheckStability(const Model<float>&);
template std::vector<StabilityWarning> CheckStability(const Model<double>&);

}  // namespace msd
