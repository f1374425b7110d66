// Copies a Model's state into a SceneSnapshot within its capacity. No allocation: the audio
// thread calls it (through ScenePlayer::Snapshot).
#pragma once

#include <algorithm>
#include <span>

#include "engine/descriptors.h"
#include "engine/model.h"
#include "instruments/play/scene_snapshot.h"

namespace msd {

// `colourById` is indexed by creation number (ids past its end have no colour).
template <typename S>
void FillSnapshot(const Model<S>& model, std::span<const float> colourById, SceneSnapshot& out) {
  const int dims = std::min(model.Dims(), out.dimsCapacity);
  out.dims = dims;
  out.massCount = std::min(model.MassCount(), out.massCapacity);
  out.linkCount = 0;
  out.tick = static_cast<std::int64_t>(model.Tick());
  out.grabbed = model.Grabbed() < out.massCount ? model.Grabbed() : -1;
  for (int m = 0; m < out.massCount; ++m) {
    const S* x = model.Position(m);
    for (int a = 0; a < dims; ++a)
      out.position[static_cast<std::size_t>(m) * dims + a] = static_cast<float>(x[a]);
    const int id = model.MassId(m);
    out.massId[m] = id;
    out.colour[m] = id >= 0 && id < static_cast<int>(colourById.size()) ? colourById[id] : -1.0f;
    out.mobile[m] = model.IsMobile(m) ? 1 : 0;
  }
  for (int l = 0; l < model.LinkCount() && out.linkCount < out.linkCapacity; ++l) {
    const int m1 = model.LinkMass1(l), m2 = model.LinkMass2(l);
    if (m1 >= out.massCount || m2 >= out.massCount) continue;
    out.linkMass[2 * out.linkCount] = m1;
    out.linkMass[2 * out.linkCount + 1] = m2;
    ++out.linkCount;
  }
  for (int a = 0; a < dims; ++a) {  // §5.2
    const Statistic p = MassStatistic(model, MassQuantity::kPosition, a);
    const Statistic v = MassStatistic(model, MassQuantity::kSpeed, a);
    out.meanPosition[a] = static_cast<float>(p.mean);
    out.stdPosition[a] = static_cast<float>(p.stddev);
    out.meanSpeed[a] = static_cast<float>(v.mean);
    out.stdSpeed[a] = static_cast<float>(v.stddev);
  }
  const Statistic len = LengthStatistic(model);
  out.meanLength = static_cast<float>(len.mean);
  out.stdLength = static_cast<float>(len.stddev);
  ++out.serial;
}

}  // namespace msd
