// The OSC input socket (UDP, docs/osc.md): its own socket, read by the control loop when
// poll() says so (one thread, so edits and commands keep one producer each). Each datagram is
// decoded with liblo's lo_message_deserialise (no lo_server, hence no liblo queue: bundles
// are unpacked here), and each message handed to the handler with its sender's address.
// Datagrams liblo cannot decode are counted and answered on /msd/error.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "host/osc_decoder.h"

namespace msd::host {

class OscReceiver {
 public:
  // Control thread. Binds UDP `bindAddress`:`port`. Throws HostError with one line.
  OscReceiver(const std::string& bindAddress, int port);
  ~OscReceiver();
  OscReceiver(const OscReceiver&) = delete;
  OscReceiver& operator=(const OscReceiver&) = delete;

  int Fd() const { return fd_; }
  int Port() const { return port_; }
  // At most this many datagrams, and about this long, a Drain: under any flood the control
  // loop comes back to `quit` and signals within 100 ms (docs/reliability.md).
  static constexpr int kMaxSlice = 256;
  static constexpr long long kMaxSliceNs = 20'000'000;

  // Control thread: reads the datagrams waiting, in one bounded slice (never blocks), and calls
  // `handle` for each message in them; `bad` for datagrams that do not decode. Returns the
  // datagrams read; the rest wait in the socket for the next call.
  int Drain(const std::function<void(const OscIncoming&)>& handle,
            const std::function<void(const OscReply& from, const std::string& why)>& bad);

  std::uint64_t Datagrams() const { return datagrams_; }
  std::uint64_t Messages() const { return decoder_.Messages(); }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::vector<char> buffer_;
  OscDecoder decoder_;
  std::uint64_t datagrams_ = 0;
};

}  // namespace msd::host
