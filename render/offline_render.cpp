#include "render/offline_render.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "instruments/play/polyphony.h"

namespace msd::render {

OfflineRenderResult RenderOffline(std::shared_ptr<const Scene> scene,
                                  const OfflineRenderOptions& o) {
  ScenePlayer player(std::move(scene), o.sampleRate, o.blockFrames);
  return RenderOffline(player, o);
}

OfflineRenderResult RenderOffline(ScenePlayer& player, const OfflineRenderOptions& o) {
  if (o.tickObserver) player.SetTickObserver(o.tickObserver);
  if (!o.gestures) player.SkipGestures();
  OfflineRenderResult r;
  r.channels = player.Channels();
  r.warnings = player.Warnings();
  const auto total = static_cast<std::int64_t>(std::llround(o.seconds * o.sampleRate));
  r.interleaved.assign(static_cast<size_t>(total) * r.channels, 0.0f);

  std::vector<MidiMessage> block;
  block.reserve(o.midi.size());
  size_t next = 0;
  std::int64_t lastReport = 0;
  for (std::int64_t start = 0; start < total; start += o.blockFrames) {
    const int frames = static_cast<int>(std::min<std::int64_t>(o.blockFrames, total - start));
    block.clear();
    // An event at time t lands on sample round(t * rate), at its offset inside the block.
    while (next < o.midi.size()) {
      const auto at = static_cast<std::int64_t>(std::llround(o.midi[next].seconds * o.sampleRate));
      if (at >= start + frames) break;
      const TimedMidiEvent& e = o.midi[next++];
      block.push_back({static_cast<std::uint32_t>(std::max<std::int64_t>(0, at - start)), e.status,
                       e.data1, e.data2});
    }
    player.Process(block,
                   std::span<float>(r.interleaved)
                       .subspan(static_cast<size_t>(start) * r.channels,
                                static_cast<size_t>(frames) * r.channels),
                   frames);
    if (o.progress && start - lastReport >= static_cast<std::int64_t>(o.sampleRate)) {
      lastReport = start;
      o.progress(static_cast<double>(start) / static_cast<double>(total));
    }
  }
  if (o.progress) o.progress(1.0);
  r.counters = player.Counters();
  if (r.counters.notesClamped > 0 && player.Polyphonic())  // [scene] polyphony
    r.warnings.push_back("polyphony: note " + std::to_string(r.counters.firstClampedNote) +
                         " is above the playable range: clamped to note " +
                         std::to_string(r.counters.clampedToNote) + " (" +
                         std::to_string(r.counters.notesClamped) + " notes clamped)");
  return r;
}

}  // namespace msd::render
