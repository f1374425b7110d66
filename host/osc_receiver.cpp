#include "host/osc_receiver.h"

#include <arpa/inet.h>
#include <lo/lo.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "host/audio_stream.h"

namespace msd::host {

namespace {

std::uint32_t ReadBe32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return ntohl(v);
}

}  // namespace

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
  for (;;) {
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
    if (!Decode(buffer_.data(), static_cast<std::size_t>(got), 1, 0, reply, handle, why))
      bad(reply, why);
  }
  return n;
}

bool OscReceiver::Decode(const char* data, std::size_t size, std::uint64_t timetag, int depth,
                         const OscReply& from,
                         const std::function<void(const OscIncoming&)>& handle, std::string& why) {
  if (size >= 8 && std::memcmp(data, "#bundle", 8) == 0) {
    if (depth > 8) {
      why = "bundles nested too deep";
      return false;
    }
    if (size < 16 || size % 4 != 0) {
      why = "truncated bundle";
      return false;
    }
    const std::uint64_t tt = (std::uint64_t{ReadBe32(data + 8)} << 32) | ReadBe32(data + 12);
    std::size_t at = 16;
    while (at < size) {
      if (size - at < 4) {
        why = "truncated bundle element";
        return false;
      }
      const std::uint32_t n = ReadBe32(data + at);
      at += 4;
      if (n > size - at || n % 4 != 0) {
        why = "truncated bundle element";
        return false;
      }
      if (!Decode(data + at, n, tt, depth + 1, from, handle, why)) return false;
      at += n;
    }
    return true;
  }
  int result = 0;
  // liblo validates the path, the type tags and every argument's length against `size`.
  lo_message m = lo_message_deserialise(const_cast<char*>(data), size, &result);
  if (m == nullptr) {
    why = "not an OSC packet (liblo error " + std::to_string(result) + ")";
    return false;
  }
  const char* types = lo_message_get_types(m);
  lo_arg** argv = lo_message_get_argv(m);
  const int argc = lo_message_get_argc(m);
  args_.clear();
  for (int i = 0; i < argc; ++i) {
    OscArg a;
    a.type = types[i];
    switch (a.type) {
      case 'i':
        a.number = argv[i]->i;
        break;
      case 'h':
        a.number = static_cast<double>(argv[i]->h);
        break;
      case 'f':
        a.number = argv[i]->f;
        break;
      case 'd':
        a.number = argv[i]->d;
        break;
      case 's':
      case 'S':
        a.text = &argv[i]->s;
        break;
      default:
        break;  // kept with its tag: the parser refuses it
    }
    args_.push_back(a);
  }
  ++messages_;
  OscIncoming in{std::string_view(data, strnlen(data, size)), args_, from, timetag};
  try {
    handle(in);
  } catch (...) {
    lo_message_free(m);
    throw;
  }
  lo_message_free(m);
  return true;
}

}  // namespace msd::host
