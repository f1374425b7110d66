#include "instruments/edit/command_gate.h"

#include <utility>

namespace msd {

CommandGate::CommandGate(ScenePlayer& player, Post post, std::optional<TickBudget> budget)
    : player_(&player), post_(std::move(post)), budget_(std::move(budget)) {}

void CommandGate::SetPlayer(ScenePlayer& player, std::optional<TickBudget> budget) {
  player_ = &player;
  budget_ = std::move(budget);
}

std::string CommandGate::Scene(const SceneCommand& c, std::int64_t atSample) {
  if (budget_)
    if (std::string why = budget_->Refusal(c); !why.empty()) return why;
  if (!post_(c, atSample)) return kQueueFull;
  if (budget_) budget_->Accept(c);
  return "";
}

std::string CommandGate::Edit(const std::string& text, std::int64_t atSample, bool checkSize) {
  return PostEdit(player_->PrepareEdit(text), atSample, checkSize);
}

std::string CommandGate::Message(const MsdMessage& message, std::int64_t atSample, bool checkSize) {
  return PostEdit(player_->PrepareMessage(message), atSample, checkSize);
}

std::string CommandGate::PostEdit(SceneEdit* e, std::int64_t atSample, bool checkSize) {
  // The model's size as this edit leaves it (the copy has run it).
  const std::size_t elements = player_->EditedElements();
  std::string why = budget_ && checkSize ? budget_->SizeRefusal(elements) : "";
  if (why.empty()) {
    if (post_(SceneCommand::Edit{e}, atSample)) {
      if (budget_) budget_->SetElements(elements);
      return "";
    }
    why = kQueueFull;
  }
  player_->CancelEdit(e);  // the copy forgets it
  return why;
}

}  // namespace msd
