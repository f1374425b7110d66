#include "host/osc_stream.h"

#include <algorithm>
#include <cstring>

#include "engine/msd_program.h"

namespace msd::host {

namespace {

const std::string kNoName;  // a descriptor's item has no id or name

// Copies a get op's answers into one frame's storage; real-time safe.
class FrameSink : public MsdAnswerSink {
 public:
  FrameSink(OscItem* items, int itemCap, float* values, int valueCap)
      : items_(items), itemCap_(itemCap), values_(values), valueCap_(valueCap) {}
  void Answer(const MsdOp& op, int id, const std::string& name, const double* v,
              int count) override {
    if (valueCount_ + count > valueCap_ || (listItem_ < 0 && itemCount_ >= itemCap_) ||
        (listItem_ >= 0 && items_[listItem_].count + count > 65535)) {
      truncated_ = true;
      return;
    }
    if (op.form == MsdGetForm::kList && listItem_ >= 0) {  // msd's flat list: one message
      for (int i = 0; i < count; ++i) values_[valueCount_++] = static_cast<float>(v[i]);
      items_[listItem_].count = static_cast<std::uint16_t>(items_[listItem_].count + count);
      return;
    }
    if (op.form == MsdGetForm::kList) listItem_ = itemCount_;
    OscItem& it = items_[itemCount_++];
    it.what = what_;
    if (!what_.descriptor) {  // infosL answers Mass, then Link (op.selector says which)
      it.what.selector = op.selector;
      it.what.form = op.form;
    }
    it.id = id;
    const std::size_t n = std::min(name.size(), sizeof it.name - 1);
    std::memcpy(it.name, name.data(), n);
    it.name[n] = '\0';
    it.count = static_cast<std::uint16_t>(count);
    it.offset = static_cast<std::uint32_t>(valueCount_);
    for (int i = 0; i < count; ++i) values_[valueCount_++] = static_cast<float>(v[i]);
  }
  void EndOp(const MsdOp&) override { listItem_ = -1; }
  OscSelection what_;
  int itemCount_ = 0;
  int listItem_ = -1;  // the flat list being gathered
  bool truncated_ = false;

 private:
  OscItem* items_;
  int itemCap_;
  float* values_;
  int valueCap_, valueCount_ = 0;
};

}  // namespace

OscStream::OscStream(int frames, int items, int values, std::vector<OscSelection> entries,
                     int every, std::vector<std::string> addresses)
    : itemsPerFrame_(std::max(1, items)),
      valuesPerFrame_(std::max(1, values)),
      entries_(std::move(entries)),
      every_(std::max(0, every)),
      addresses_(std::move(addresses)),
      frames_(static_cast<std::size_t>(std::max(2, frames))),
      items_(frames_.size() * static_cast<std::size_t>(itemsPerFrame_)),
      values_(frames_.size() * static_cast<std::size_t>(valuesPerFrame_)) {
  for (std::size_t f = 0; f < frames_.size(); ++f) {
    frames_[f].items = items_.data() + f * itemsPerFrame_;
    frames_[f].values = values_.data() + f * valuesPerFrame_;
  }
}

const std::string& OscStream::Address(int entry) const {
  return entry >= 0 && entry < static_cast<int>(addresses_.size()) ? addresses_[entry] : kNoName;
}

bool OscStream::PostQuery(const OscQuery& query) {
  if (queries_.TryPush(query)) return true;
  queriesDropped_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void OscStream::OnTick(const ScenePlayer& player) noexcept {
  if (every_ <= 0 || entries_.empty() || &player != active_.load(std::memory_order_acquire)) return;
  if (player.Ticks() % every_ != 0) return;  // no SceneCounters copy a tick
  Write(player, entries_, false, nullptr);
}

void OscStream::AfterBlock(const ScenePlayer& player) noexcept {
  OscQuery q;
  while (queries_.TryPop(q))
    Write(player, std::span<const OscSelection>(q.what.data(), static_cast<std::size_t>(q.count)),
          true, &q.reply);
}

void OscStream::BeforeBlock(const ScenePlayer& player, std::int64_t nowNs, int frames) noexcept {
  clock_.Anchor(&player, player.SampleClock(), nowNs, frames, player.SampleRate());
}

void OscStream::Write(const ScenePlayer& player, std::span<const OscSelection> what, bool isQuery,
                      const OscReply* reply) noexcept {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  if (tail - head_.load(std::memory_order_acquire) >= frames_.size()) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const std::size_t slot = tail % frames_.size();
  OscItem* items = items_.data() + slot * itemsPerFrame_;
  FrameSink sink(items, itemsPerFrame_, values_.data() + slot * valuesPerFrame_, valuesPerFrame_);
  for (const OscSelection& s : what) {
    if (s.descriptor) {  // §5.2: one value an axis, or one for the links' lengths
      const bool lengths =
          s.source == SourceKind::kMeanLength || s.source == SourceKind::kStdLength;
      const int n = lengths ? 1 : std::min(player.Dims(), 3);
      double v[3] = {0, 0, 0};
      for (int a = 0; a < n; ++a) v[a] = player.Descriptor(s.source, a);
      sink.what_ = s;
      sink.Answer(MsdOp{}, -1, kNoName, v, n);
      continue;
    }
    MsdOp op;
    op.verb = s.verb;
    op.selector = s.selector;
    op.form = s.form;
    op.axis = s.axis;
    op.target = s.target;
    sink.what_ = s;
    player.Answer(op, sink);
  }
  OscFrame& f = frames_[slot];
  f.tick = static_cast<std::int64_t>(player.Counters().ticks);
  f.sample = player.SampleClock();
  f.isQuery = isQuery;
  f.truncated = sink.truncated_;
  if (reply != nullptr) f.reply = *reply;
  f.itemCount = static_cast<std::uint32_t>(sink.itemCount_);
  if (sink.truncated_) truncated_.fetch_add(1, std::memory_order_relaxed);
  written_.fetch_add(1, std::memory_order_relaxed);
  tail_.store(tail + 1, std::memory_order_release);
}

const OscFrame* OscStream::Front() {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  if (head == tail_.load(std::memory_order_acquire)) return nullptr;
  return &frames_[head % frames_.size()];
}

void OscStream::Pop() {
  head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
}

OscStreamCounters OscStream::Counters() const {
  OscStreamCounters c;
  c.framesWritten = written_.load(std::memory_order_relaxed);
  c.framesDropped = dropped_.load(std::memory_order_relaxed);
  c.framesTruncated = truncated_.load(std::memory_order_relaxed);
  c.queriesDropped = queriesDropped_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace msd::host
