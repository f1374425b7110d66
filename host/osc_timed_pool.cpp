#include "host/osc_timed_pool.h"

#include <algorithm>
#include <cstring>

namespace msd::host {

OscTimedPool::OscTimedPool(int capacity, int perSender)
    : slots_(static_cast<std::size_t>(std::max(1, capacity))) {
  perSender_ = perSender > 0 ? static_cast<std::size_t>(perSender)
                             : std::max<std::size_t>(1, slots_.size() / 4);
}

namespace {

bool SameSender(const OscReply& a, const OscReply& b) {
  return std::strncmp(a.host, b.host, sizeof a.host) == 0 &&
         std::strncmp(a.port, b.port, sizeof a.port) == 0;
}

}  // namespace

OscTimedPool::HoldResult OscTimedPool::Hold(const OscIncoming& in, std::int64_t dueNs,
                                            std::int64_t releaseNs, std::int64_t nowNs) {
  HoldResult result = HoldResult::kHeld;
  std::size_t text = 0;
  for (const OscArg& a : in.args) text += a.text.size();
  Slot* free = nullptr;
  std::size_t fromSender = 0;
  for (Slot& s : slots_) {
    if (!s.used && free == nullptr) free = &s;
    if (s.used && SameSender(s.from, in.from)) ++fromSender;
  }
  if (dueNs - nowNs > kMaxAheadNs)
    result = HoldResult::kTooFarAhead;
  else if (in.path.size() > kMaxPath || in.args.size() > kMaxArgs || text > kMaxText)
    result = HoldResult::kTooLarge;
  else if (free == nullptr)
    result = HoldResult::kFull;
  else if (fromSender >= perSender_)
    result = HoldResult::kSenderFull;
  if (result != HoldResult::kHeld) {
    ++overflow_;
    return result;
  }
  Slot& s = *free;
  s.used = true;
  s.seq = seq_++;
  s.dueNs = dueNs;
  s.releaseNs = releaseNs;
  s.from = in.from;
  s.pathLen = in.path.size();
  if (s.pathLen > 0) std::memcpy(s.path, in.path.data(), s.pathLen);
  s.argc = in.args.size();
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.argc; ++i) {
    s.args[i] = in.args[i];
    const std::string_view t = in.args[i].text;
    // An empty text may have no data at all (a null pointer): memcpy is not called for it.
    if (!t.empty()) std::memcpy(s.text + at, t.data(), t.size());
    s.args[i].text = std::string_view(s.text + at, t.size());
    at += t.size();
  }
  ++used_;
  ++held_;
  return HoldResult::kHeld;
}

std::string OscTimedPool::Refusal(HoldResult r) const {
  switch (r) {
    case HoldResult::kHeld:
      break;
    case HoldResult::kFull:
      return "timed pool full (" + std::to_string(Capacity()) + " messages held)";
    case HoldResult::kSenderFull:
      return "timed pool: this sender holds " + std::to_string(perSender_) +
             " messages, the most one sender may";
    case HoldResult::kTooLarge:
      return "timed pool: the message is too large to hold (at most " + std::to_string(kMaxArgs) +
             " arguments, " + std::to_string(kMaxText) + " bytes of text)";
    case HoldResult::kTooFarAhead:
      return "timed more than " + std::to_string(kMaxAheadNs / 1'000'000'000) +
             " s ahead: not held";
  }
  return {};
}

std::size_t OscTimedPool::Clear() {
  const std::size_t n = used_;
  for (Slot& s : slots_) s.used = false;
  used_ = 0;
  return n;
}

int OscTimedPool::Release(
    std::int64_t nowNs,
    const std::function<void(const OscIncoming& in, std::int64_t dueNs)>& handle) {
  int n = 0;
  for (;;) {
    Slot* next = nullptr;
    for (Slot& s : slots_)
      if (s.used && s.releaseNs <= nowNs &&
          (next == nullptr || s.dueNs < next->dueNs ||
           (s.dueNs == next->dueNs && s.seq < next->seq)))
        next = &s;
    if (next == nullptr) return n;
    next->used = false;  // before handle, which may throw
    --used_;
    ++n;
    OscIncoming in{std::string_view(next->path, next->pathLen),
                   std::span<const OscArg>(next->args, next->argc), next->from,
                   OscClock::kImmediately};
    handle(in, next->dueNs);
  }
}

std::int64_t OscTimedPool::NextReleaseNs() const {
  std::int64_t t = kEmpty;
  for (const Slot& s : slots_)
    if (s.used && s.releaseNs < t) t = s.releaseNs;
  return t;
}

}  // namespace msd::host
