// High-level descriptors of the whole object (report §5.2, §4.5.3): mean and standard
// deviation of positions, speeds, forces and link lengths. Computed only when asked;
// nothing here allocates, so a mapping may call them on the audio thread.
#pragma once

#include <span>

#include "engine/model.h"

namespace msd {

enum class MassQuantity { kPosition, kSpeed, kForce };

struct Statistic {
  double mean = 0.0;
  double stddev = 0.0;  // population standard deviation
};

// Over `masses` (indices), or over every mass when empty, on one axis.
template <typename S>
Statistic MassStatistic(const Model<S>& model, MassQuantity what, int axis,
                        std::span<const int> masses = {});

// Over `links` (indices), or over every link when empty: L[n] for each link's kind.
template <typename S>
Statistic LengthStatistic(const Model<S>& model, std::span<const int> links = {});

template <typename S>
double MassValue(const Model<S>& model, MassQuantity what, int mass, int axis) {
  switch (what) {
    case MassQuantity::kPosition:
      return model.Masses().Position(mass, axis);
    case MassQuantity::kSpeed:
      return model.Masses().Speed(mass, axis);
    case MassQuantity::kForce:
      return model.Masses().Force(mass, axis);
  }
  return 0.0;
}

}  // namespace msd
