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

#include "host/osc_request.h"
#include "host/osc_stream.h"

namespace msd::host {

struct OscIncoming {
  std::string_view path;
  std::span<const OscArg> args;
  OscReply from;
  std::uint64_t timetag = 1;  // OSC time of the enclosing bundle (1: immediately)
};

class OscReceiver {
 public:
  // Control thread. Binds UDP `bindAddress`:`port`. Throws HostError with one line.
  OscReceiver(const std::string& bindAddress, int port);
  ~OscReceiver();
  OscReceiver(const OscReceiver&) = delete;
  OscReceiver& operator=(const OscReceiver&) = delete;

  int Fd() const { return fd_; }
  int Port() const { return port_; }
  // Control thread: reads every datagram waiting (never blocks) and calls `handle` for each
  // message in it; `bad` for datagrams that do not decode. Returns the datagrams read.
  int Drain(const std::function<void(const OscIncoming&)>& handle,
            const std::function<void(const OscReply& from, const std::string& why)>& bad);

  std::uint64_t Datagrams() const { return datagrams_; }
  std::uint64_t Messages() const { return messages_; }

 private:
  bool Decode(const char* data, std::size_t size, std::uint64_t timetag, int depth,
              const OscReply& from, const std::function<void(const OscIncoming&)>& handle,
              std::string& why);

  int fd_ = -1;
  int port_ = 0;
  std::vector<char> buffer_;
  std::vector<OscArg> args_;
  std::uint64_t datagrams_ = 0, messages_ = 0;
};

}  // namespace msd::host
