#include "host/osc_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "host/audio_stream.h"

namespace msd::host {

OscReceiver::OscReceiver(const std::string& bindAddress, int port) : port_(port), buffer_(65536) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, bindAddress.c_str(), &a.sin_addr) != 1)
    throw HostError("--osc-bind: '" + bindAddress + "' is not an IPv4 address");
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw HostError(std::string("--osc-in: socket: ") + std::strerror(errno));
  int big = 4 << 20;  // room for floods between two polls
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    close(fd_);
    throw HostError("--osc-in: cannot listen on UDP " + bindAddress + ":" + std::to_string(port) +
                    ": " + std::strerror(e));
  }
}

OscReceiver::~OscReceiver() {
  if (fd_ >= 0) close(fd_);
}

int OscReceiver::Drain(const std::function<void(const OscIncoming&)>& handle,
                       const std::function<void(const OscReply&, const std::string&)>& bad) {
  int n = 0;
  const auto start = std::chrono::steady_clock::now();
  while (n < kMaxSlice && (n == 0 || std::chrono::steady_clock::now() - start <
                                         std::chrono::nanoseconds(kMaxSliceNs))) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t got =
        recvfrom(fd_, buffer_.data(), buffer_.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (got < 0) break;  // EAGAIN: nothing more now
    ++n;
    ++datagrams_;
    OscReply reply;
    inet_ntop(AF_INET, &from.sin_addr, reply.host, sizeof reply.host);
    std::snprintf(reply.port, sizeof reply.port, "%u", unsigned{ntohs(from.sin_port)});
    std::string why;
    if (!decoder_.Decode(buffer_.data(), static_cast<std::size_t>(got), reply, handle, why))
      bad(reply, why);
  }
  return n;
}

}  // namespace msd::host
