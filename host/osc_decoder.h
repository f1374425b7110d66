// One OSC datagram decoded (docs/osc.md): a message, or a bundle of them (nested at most 8
// deep), each message decoded with liblo's lo_message_deserialise, which validates the path,
// the type tags and every argument's length. No socket here: OscReceiver reads the datagrams,
// and the fuzz harness of the OSC door (tests/fuzz/fuzz_osc_packet.cpp) feeds bytes directly.
// Control thread.
#pragma once

#include <cstddef>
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

class OscDecoder {
 public:
  // Calls `handle` for each message of the datagram, in order. Returns false with `why` when
  // the datagram (or an element of its bundle) does not decode; what handle throws passes on.
  bool Decode(const char* data, std::size_t size, const OscReply& from,
              const std::function<void(const OscIncoming&)>& handle, std::string& why);
  std::uint64_t Messages() const { return messages_; }

 private:
  bool Decode(const char* data, std::size_t size, std::uint64_t timetag, int depth,
              const OscReply& from, const std::function<void(const OscIncoming&)>& handle,
              std::string& why);

  std::vector<OscArg> args_;
  std::uint64_t messages_ = 0;
};

}  // namespace msd::host
