#include "host/osc_sender.h"

#include <lo/lo.h>

#include <chrono>
#include <cstring>
#include <string>

#include "host/audio_stream.h"

namespace msd::host {

namespace {

constexpr std::size_t kMaxBundleBytes = 60000;

// msd's outlet name of an answer as an address: /msd/massesPosNo, /msd/linksLenghtsMean...
std::string AnswerAddress(const OscSelection& w) {
  return std::string("/msd/") + MsdAnswerName(w.selector, w.form, w.axis);
}

// A §5.2 descriptor's address: /msd/<its name in [[map]] and [[osc]]>.
const char* DescriptorAddress(SourceKind k) {
  switch (k) {
    case SourceKind::kStdPosition:
      return "/msd/std_position";
    case SourceKind::kMeanSpeed:
      return "/msd/mean_speed";
    case SourceKind::kStdSpeed:
      return "/msd/std_speed";
    case SourceKind::kMeanForce:
      return "/msd/mean_force";
    case SourceKind::kStdForce:
      return "/msd/std_force";
    case SourceKind::kMeanLength:
      return "/msd/mean_length";
    case SourceKind::kStdLength:
      return "/msd/std_length";
    default:
      return "/msd/mean_position";
  }
}

}  // namespace

void SplitHostPort(const std::string& text, std::string& host, std::string& port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size() ||
      text.find_first_not_of("0123456789", colon + 1) != std::string::npos)
    throw HostError("--osc-out: '" + text + "' is not HOST:PORT");
  host = text.substr(0, colon);
  port = text.substr(colon + 1);
}

OscSender::OscSender(OscStream& stream, const std::string& out) : stream_(stream) {
  if (!out.empty()) SplitHostPort(out, host_, port_);
  thread_ = std::thread([this] { Run(); });
}

void OscSender::Stop() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

OscSender::~OscSender() {
  Stop();
  if (out_ != nullptr) lo_address_free(static_cast<lo_address>(out_));
}

void OscSender::Run() {
  while (!stop_.load(std::memory_order_acquire)) {
    bool any = false;
    while (const OscFrame* f = stream_.Front()) {
      Send(*f);
      stream_.Pop();
      any = true;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  while (const OscFrame* f = stream_.Front()) {  // what the last ticks wrote
    Send(*f);
    stream_.Pop();
  }
}

void SendOscErrorTo(const char* host, const char* port, const std::string& text) {
  if (host == nullptr || host[0] == '\0') return;
  lo_address to = lo_address_new(host, port);
  if (to == nullptr) return;
  lo_send(to, "/msd/error", "s", text.c_str());
  lo_address_free(to);
}

void OscSender::Send(const OscFrame& f) {
  // A query without --osc-out answers its sender; the stream needs --osc-out.
  const char* host = host_.c_str();
  const char* port = port_.c_str();
  if (host_.empty()) {
    if (!f.isQuery || f.reply.host[0] == '\0') return;
    host = f.reply.host;
    port = f.reply.port;
  }
  if (!host_.empty() && out_ == nullptr) out_ = lo_address_new(host, port);
  lo_address to = host_.empty() ? lo_address_new(host, port) : static_cast<lo_address>(out_);
  if (to == nullptr) {
    errors_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const auto tick = static_cast<std::int32_t>(f.tick);
  // The bundle's time tag: when the tick's sample sounds, on the clock time tags in use
  // (osc_clock.h); a frame written before any block anchored the clock goes out as "now".
  lo_timetag when = LO_TT_IMMEDIATE;
  if (stream_.Clock().Anchored()) {
    const std::uint64_t tt = stream_.Clock().TimetagOf(stream_.Clock().NsOf(f.sample));
    when.sec = static_cast<std::uint32_t>(tt >> 32);
    when.frac = static_cast<std::uint32_t>(tt & 0xffffffffu);
  }
  auto newBundle = [&](std::size_t& bytes) {
    lo_bundle b = lo_bundle_new(when);
    lo_message t = lo_message_new();
    lo_message_add_int32(t, tick);
    lo_bundle_add_message(b, "/msd/tick", t);
    bytes = 16 + 4 + lo_message_length(t, "/msd/tick");
    return b;
  };
  auto flush = [&](lo_bundle b) {
    if (lo_send_bundle(to, b) < 0)
      errors_.fetch_add(1, std::memory_order_relaxed);
    else
      sent_.fetch_add(1, std::memory_order_relaxed);
    lo_bundle_free_recursive(b);
  };
  std::size_t bytes = 0;
  lo_bundle b = newBundle(bytes);
  std::size_t inBundle = 0;
  for (std::uint32_t i = 0; i < f.itemCount; ++i) {
    const OscItem& it = f.items[i];
    lo_message m = lo_message_new();
    // As msd's outlets: SEL NO and SELNo NO the creation number first, SELName ID and SELId ID
    // the name, Mass and Link (infosL) both; statistics, flat lists and descriptors none.
    const MsdGetForm form = it.what.form;
    const bool descriptor = it.what.descriptor;
    if (!descriptor &&
        (form == MsdGetForm::kEach || form == MsdGetForm::kNo || form == MsdGetForm::kInfo))
      lo_message_add_int32(m, it.id);
    if (!descriptor &&
        (form == MsdGetForm::kName || form == MsdGetForm::kId || form == MsdGetForm::kInfo))
      lo_message_add_string(m, it.name);
    for (int k = 0; k < it.count; ++k) lo_message_add_float(m, f.values[it.offset + k]);
    const std::string& own = stream_.Address(it.what.entry);
    const std::string answer = descriptor || !own.empty() ? std::string() : AnswerAddress(it.what);
    const char* path = !own.empty() ? own.c_str()
                       : descriptor ? DescriptorAddress(it.what.source)
                                    : answer.c_str();
    const std::size_t len = 4 + lo_message_length(m, path);
    if (inBundle > 0 && bytes + len > kMaxBundleBytes) {
      flush(b);
      b = newBundle(bytes);
      inBundle = 0;
    }
    lo_bundle_add_message(b, path, m);
    bytes += len;
    ++inBundle;
  }
  flush(b);
  if (to != out_) lo_address_free(to);
}

}  // namespace msd::host
