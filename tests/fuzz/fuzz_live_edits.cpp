// libFuzzer harness, stateful: a fuzzed session of live edits (PrepareEdit, then
// Apply(SceneCommand::Edit)), scene commands of every kind the terminal speaks, notes and block
// sizes against one running scene (an msd string with scheduled plucks). Each input line is
// one terminal command (host/terminal_command.h); its first byte also picks the next block's
// size. After every block: no exception, finite output, counters that only grow. Clock settings
// pass the tick budget first (instruments/play/tick_budget.h), as they do live.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "host/terminal_command.h"
#include "instruments/play/scene_edit.h"
#include "instruments/play/tick_budget.h"

namespace {

struct Session {
  std::unique_ptr<msd::ScenePlayer> player;
  msd::SceneCounters last;
};

void Check(const Session& s, msd::SceneCounters& last) {
  const msd::SceneCounters c = s.player->Counters();
  if (c.ticks < last.ticks || c.midiEvents < last.midiEvents ||
      c.messagesApplied < last.messagesApplied)
    msd::fuzz::Bug("a counter went backwards");
  last = c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace msd;
  if (size > 64 * 1024) return 0;
  constexpr int kMaxBlock = 256;
  static const auto scene = LoadScene(std::string(MSD_SOURCE_DIR) + "/presets/examples/string.msd");
  // As `msdsynth play` does: a clock setting the machine cannot afford is refused.
  static const TickCost cost = MeasureTickCost(scene, 48000);
  Session s;
  s.player = std::make_unique<ScenePlayer>(scene, 48000, kMaxBlock);
  TickBudget budget = TickBudget::Of(*s.player, cost);
  std::vector<float> out(kMaxBlock * static_cast<std::size_t>(s.player->Channels()));
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  int lines = 0;
  for (std::string line; std::getline(in, line) && lines < 100; ++lines) {
    std::vector<MidiMessage> midi;
    host::TerminalCommand c;
    try {
      c = host::ParseTerminalCommand(line);
    } catch (const std::invalid_argument&) {
    }
    using K = host::TerminalCommand::Kind;
    if (c.kind == K::kScene) {
      if (budget.Refusal(c.scene).empty()) {
        s.player->Apply(c.scene);
        budget.Accept(c.scene);
      }
    } else if (c.kind == K::kNoteOn || c.kind == K::kNoteOff) {
      midi.push_back({0, static_cast<std::uint8_t>(c.kind == K::kNoteOn ? 0x90 : 0x80), c.note,
                      c.kind == K::kNoteOn ? c.velocity : std::uint8_t{0}});
    } else if (c.kind == K::kEdit) {
      try {
        SceneEdit* e = s.player->PrepareEdit(c.edit);
        const std::size_t elements = s.player->EditedElements();
        if (budget.SizeRefusal(elements).empty()) {  // as live: not past the budget
          s.player->Apply(SceneCommand::Edit{e});
          budget.SetElements(elements);
        } else {
          s.player->CancelEdit(e);
        }
      } catch (const std::exception&) {
        // a bad message, or too many edits in flight: one error line
      }
    }
    const int frames = line.empty() ? 64 : 1 + static_cast<std::uint8_t>(line[0]) % kMaxBlock;
    s.player->Process(midi, std::span<float>(out.data(), frames * s.player->Channels()), frames);
    fuzz::CheckFinite(std::span<const float>(out.data(), frames * s.player->Channels()));
    Check(s, s.last);
    s.player->CollectEdits();
  }
  return 0;
}
