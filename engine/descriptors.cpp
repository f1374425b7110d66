#include "engine/descriptors.h"

#include <cmath>

namespace msd {

namespace {
// Welford's running mean and variance: one pass, stable.
struct Running {
  double mean = 0, m2 = 0;
  long n = 0;
  void Add(double x) {
    ++n;
    const double delta = x - mean;
    mean += delta / static_cast<double>(n);
    m2 += delta * (x - mean);
  }
  Statistic Result() const { return {mean, n > 0 ? std::sqrt(m2 / static_cast<double>(n)) : 0.0}; }
};
}  // namespace

template <typename S>
Statistic MassStatistic(const Model<S>& model, MassQuantity what, int axis,
                        std::span<const int> masses) {
  Running r;
  if (masses.empty())
    for (int m = 0; m < model.MassCount(); ++m) r.Add(MassValue(model, what, m, axis));
  else
    for (int m : masses) r.Add(MassValue(model, what, m, axis));
  return r.Result();
}

template <typename S>
Statistic LengthStatistic(const Model<S>& model, std::span<const int> links) {
  Running r;
  if (links.empty())
    for (int l = 0; l < model.LinkCount(); ++l) r.Add(model.Links().Length(l));
  else
    for (int l : links) r.Add(model.Links().Length(l));
  return r.Result();
}

template Statistic MassStatistic(const Model<float>&, MassQuantity, int, std::span<const int>);
template Statistic MassStatistic(const Model<double>&, MassQuantity, int, std::span<const int>);
template Statistic LengthStatistic(const Model<float>&, std::span<const int>);
template Statistic LengthStatistic(const Model<double>&, std::span<const int>);

}  // namespace msd
