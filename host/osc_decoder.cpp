#include "host/osc_decoder.h"

#include <arpa/inet.h>
#include <lo/lo.h>

#include <cstdint>
#include <cstring>

namespace msd::host {

namespace {

std::uint32_t ReadBe32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return ntohl(v);
}

template <typename T>
T Load(const void* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

bool OscDecoder::Decode(const char* data, std::size_t size, const OscReply& from,
                        const std::function<void(const OscIncoming&)>& handle, std::string& why) {
  return Decode(data, size, 1, 0, from, handle, why);
}

bool OscDecoder::Decode(const char* data, std::size_t size, std::uint64_t timetag, int depth,
                        const OscReply& from, const std::function<void(const OscIncoming&)>& handle,
                        std::string& why) {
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
    // liblo's argv points into the datagram, 4-byte aligned only: lo_arg (8-byte aligned) is
    // never dereferenced, its bytes are copied (UBSan's misaligned access, found by fuzzing).
    const void* at = argv[i];
    switch (a.type) {
      case 'i':
        a.number = Load<std::int32_t>(at);
        break;
      case 'h':
        a.number = static_cast<double>(Load<std::int64_t>(at));
        break;
      case 'f':
        a.number = Load<float>(at);
        break;
      case 'd':
        a.number = Load<double>(at);
        break;
      case 's':
      case 'S':
        a.text = static_cast<const char*>(at);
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
