#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace msd::synth::test {

// Drives a unit over `total` samples in calls of at most `block` samples, splitting calls at
// each event time (sorted) so that events land on the same sample whatever the block size:
// onEvent(t) runs before sample t, render(offset, n) renders samples [offset, offset + n).
template <typename OnEvent, typename Render>
void RunInBlocks(std::size_t total, std::size_t block, const std::vector<std::size_t>& events,
                 OnEvent onEvent, Render render) {
  std::size_t t = 0;
  std::size_t nextEvent = 0;
  while (t < total) {
    while (nextEvent < events.size() && events[nextEvent] == t) onEvent(events[nextEvent++]);
    std::size_t end = std::min(total, t + block);
    if (nextEvent < events.size()) end = std::min(end, events[nextEvent]);
    render(t, end - t);
    t = end;
  }
}

}  // namespace msd::synth::test
