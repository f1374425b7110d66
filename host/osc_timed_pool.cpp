#include "host/osc_timed_pool.h"

#include <cstring>

namespace msd::host {

OscTimedPool::OscTimedPool(int capacity)
    : slots_(static_cast<std::size_t>(std::max(1, capacity))) {}

bool OscTimedPool::Hold(const OscIncoming& in, std::int64_t dueNs, std::int64_t releaseNs) {
  Slot* free = nullptr;
  if (used_ < slots_.size())
    for (Slot& s : slots_)
      if (!s.used) {
        free = &s;
        break;
      }
  std::size_t text = 0;
  for (const OscArg& a : in.args) text += a.text.size();
  if (free == nullptr || in.path.size() > kMaxPath || in.args.size() > kMaxArgs ||
      text > kMaxText) {
    ++overflow_;
    return false;
  }
  Slot& s = *free;
  s.used = true;
  s.seq = seq_++;
  s.dueNs = dueNs;
  s.releaseNs = releaseNs;
  s.from = in.from;
  s.pathLen = in.path.size();
  std::memcpy(s.path, in.path.data(), s.pathLen);
  s.argc = in.args.size();
  std::size_t at = 0;
  for (std::size_t i = 0; i < s.argc; ++i) {
    s.args[i] = in.args[i];
    const std::string_view t = in.args[i].text;
    std::memcpy(s.text + at, t.data(), t.size());
    s.args[i].text = std::string_view(s.text + at, t.size());
    at += t.size();
  }
  ++used_;
  ++held_;
  return true;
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
