// libFuzzer harness: the OSC door of `msdsynth play` (docs/osc.md). The input is a run of
// datagrams, each a 2-byte big-endian length and its bytes (a message or a bundle). Each is
// decoded as OscReceiver does (host/osc_decoder.h: the bundle walk and liblo's
// lo_message_deserialise), each message parsed by ParseOscRequest and applied to one running
// scene (presets/examples/string.msd) as the live session does: msd messages as edits
// (PrepareMessage), clock settings through the tick budget, notes as MIDI, `get` answered.
// A block of 64 frames follows each datagram; its output must stay finite. A message of a
// bundle timed ahead is held in the timed pool (host/osc_timed_pool.h) as live, and released
// as the datagrams go by (100 ms each); a `get` with a range, an id or a name is resolved on
// the player's copy (ScenePlayer::ResolveAnswers) as live.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "host/osc_decoder.h"
#include "host/osc_timed_pool.h"
#include "instruments/play/scene_edit.h"
#include "instruments/play/tick_budget.h"

namespace {

class CountingSink : public msd::MsdAnswerSink {
 public:
  void Answer(const msd::MsdOp&, int, const std::string&, const double* values,
              int count) override {
    for (int i = 0; i < count; ++i) sum_ += values[i];
  }
  double sum_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  using host::OscRequest;
  if (size > 64 * 1024) return 0;
  static const auto scene = LoadScene(std::string(MSD_SOURCE_DIR) + "/presets/examples/string.msd");
  static const TickCost cost = MeasureTickCost(scene, 48000);
  ScenePlayer player(scene, 48000, 64);
  TickBudget budget = TickBudget::Of(player, cost);
  host::OscDecoder decoder;
  std::vector<float> out(64 * static_cast<std::size_t>(player.Channels()));
  std::vector<MidiMessage> midi;
  CountingSink sink;
  const host::OscReply from{};
  auto handleNow = [&](const host::OscIncoming& in) {
    OscRequest r;
    try {
      r = host::ParseOscRequest(in.path, in.args, player.Dims());
      if (r.kind == OscRequest::Kind::kMsd) {
        player.Apply(SceneCommand::Edit{player.PrepareMessage(r.msd)});
      } else if (r.kind == OscRequest::Kind::kScene && budget.Refusal(r.scene).empty()) {
        player.Apply(r.scene);
        budget.Accept(r.scene);
      } else if (r.kind == OscRequest::Kind::kNote) {
        midi.push_back({0, static_cast<std::uint8_t>(r.velocity > 0 ? 0x90 : 0x80),
                        static_cast<std::uint8_t>(r.note), static_cast<std::uint8_t>(r.velocity)});
      } else if (r.kind == OscRequest::Kind::kGet) {
        // What the message names, as OscStream answers a query: one op an element.
        for (const MsdOp& op : player.ResolveAnswers(r.msd)) player.Answer(op, sink);
      }
      // kPreset loads a file by name: not from fuzzed bytes.
    } catch (const std::exception&) {
      // one /msd/error line
    }
  };
  // Steady time: 100 ms a datagram; an OSC time tag's low 32 bits as nanoseconds ahead.
  static host::OscTimedPool pool(64);
  pool.Clear();
  std::int64_t nowNs = 0;
  auto handle = [&](const host::OscIncoming& in) {
    if (in.timetag <= 1) return handleNow(in);
    const std::int64_t due = nowNs + static_cast<std::int64_t>(in.timetag & 0xFFFFFFFF) * 16;
    pool.Hold(in, due, due, nowNs);
  };
  std::size_t at = 0;
  for (int datagrams = 0; at + 2 <= size && datagrams < 64; ++datagrams) {
    const std::size_t n =
        std::min<std::size_t>((std::size_t{data[at]} << 8) | data[at + 1], size - at - 2);
    // liblo reads the datagram in place: give it its own copy, as the socket buffer is.
    std::vector<char> datagram(data + at + 2, data + at + 2 + n);
    at += 2 + n;
    std::string why;
    midi.clear();
    try {
      decoder.Decode(datagram.data(), datagram.size(), from, handle, why);
    } catch (const std::exception&) {
    }
    nowNs += 100'000'000;
    try {
      pool.Release(nowNs, [&](const host::OscIncoming& in, std::int64_t) { handleNow(in); });
    } catch (const std::exception&) {
    }
    player.Process(midi, out, 64);
    fuzz::CheckFinite(out);
    player.CollectEdits();
  }
  return 0;
}
