// The second hostile run (issue 28) at the OSC door: the timed pool (H03, H24) and the
// receiver's bounded slices (H12).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "host/osc_receiver.h"
#include "host/osc_request.h"
#include "host/osc_timed_pool.h"

namespace msd::host {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

OscReply Sender(const char* port) {
  OscReply r;
  std::strncpy(r.host, "127.0.0.1", sizeof r.host - 1);
  std::strncpy(r.port, port, sizeof r.port - 1);
  return r;
}

// H03: a string argument that is empty may have a null pointer; it was passed to memcpy (UB,
// the session exited under UBSan). Held and given back as the empty text it was.
TEST(OscTimedPool, AnEmptyTextArgumentIsHeld) {
  OscTimedPool pool(4);
  const OscArg args[] = {{'s', 0, std::string_view()}, {'s', 0, "x"}, {'i', 3, {}}};
  const OscIncoming in{"/msd/mass", args, Sender("9000"), 5};
  ASSERT_EQ(pool.Hold(in, kSecond, kSecond, 0), OscTimedPool::HoldResult::kHeld);
  int released = 0;
  pool.Release(kSecond, [&](const OscIncoming& out, std::int64_t due) {
    ++released;
    EXPECT_EQ(due, kSecond);
    EXPECT_EQ(out.path, "/msd/mass");
    ASSERT_EQ(out.args.size(), 3u);
    EXPECT_TRUE(out.args[0].text.empty());
    EXPECT_EQ(out.args[1].text, "x");
    EXPECT_EQ(out.args[2].number, 3);
  });
  EXPECT_EQ(released, 1);
}

// H24: 1,250 messages timed 10^6 s ahead held 1,024 slots for ever, and every later timed
// message was refused until a restart. A message is held at most 60 s ahead, one sender takes
// at most a quarter of the slots, and Clear (an untimed /msd/reset) empties the pool.
TEST(OscTimedPool, NothingIsHeldForEverAndOneSenderCannotFillIt) {
  OscTimedPool pool(1024);
  const OscArg args[] = {{'i', 1, {}}};
  const OscIncoming far{"/msd/bang", args, Sender("9000"), 5};
  const std::int64_t now = 100 * kSecond;
  EXPECT_EQ(pool.Hold(far, now + 1'000'000 * kSecond, now + 1'000'000 * kSecond, now),
            OscTimedPool::HoldResult::kTooFarAhead);
  EXPECT_EQ(pool.Refusal(OscTimedPool::HoldResult::kTooFarAhead),
            "timed more than 60 s ahead: not held");
  EXPECT_EQ(pool.Size(), 0u);
  ASSERT_EQ(pool.Hold(far, now + 60 * kSecond, now + 60 * kSecond, now),
            OscTimedPool::HoldResult::kHeld);
  // One sender: 256 of the 1,024, then refused; another sender still has room.
  int held = 1;
  while (pool.Hold(far, now + kSecond, now + kSecond, now) == OscTimedPool::HoldResult::kHeld)
    ++held;
  EXPECT_EQ(held, 256);
  EXPECT_EQ(pool.Hold(far, now + kSecond, now + kSecond, now),
            OscTimedPool::HoldResult::kSenderFull);
  const OscIncoming other{"/msd/bang", args, Sender("9001"), 5};
  EXPECT_EQ(pool.Hold(other, now + kSecond, now + kSecond, now), OscTimedPool::HoldResult::kHeld);
  EXPECT_EQ(pool.Size(), 257u);
  EXPECT_EQ(pool.Clear(), 257u);
  EXPECT_EQ(pool.Size(), 0u);
  EXPECT_EQ(pool.NextReleaseNs(), OscTimedPool::kEmpty);
  EXPECT_EQ(pool.Hold(far, now + kSecond, now + kSecond, now), OscTimedPool::HoldResult::kHeld);
}

// H12: a flood made Drain read until EAGAIN, so quit and SIGTERM waited for the flood to end.
// One Drain reads one bounded slice; the rest wait for the next.
TEST(OscReceiver, DrainReadsOneBoundedSlice) {
  int port = 0;
  std::unique_ptr<OscReceiver> receiver;
  for (int p = 47000 + getpid() % 1000; !receiver && p < 49000; ++p) {
    try {
      receiver = std::make_unique<OscReceiver>("127.0.0.1", p);
      port = p;
    } catch (const std::exception&) {
    }
  }
  ASSERT_TRUE(receiver);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  // "/msd/bang" with no arguments: its path and an empty type tag string, each padded to 4.
  const char message[] = "/msd/bang\0\0\0,\0\0\0";
  const int sent = 3 * OscReceiver::kMaxSlice;
  for (int i = 0; i < sent; ++i)
    ASSERT_EQ(
        sendto(fd, message, sizeof message - 1, 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
        static_cast<ssize_t>(sizeof message - 1));
  close(fd);
  int messages = 0;
  auto handle = [&](const OscIncoming& in) {
    EXPECT_EQ(in.path, "/msd/bang");
    ++messages;
  };
  auto bad = [&](const OscReply&, const std::string& why) { ADD_FAILURE() << why; };
  const int first = receiver->Drain(handle, bad);
  EXPECT_GT(first, 0);
  EXPECT_LE(first, OscReceiver::kMaxSlice);
  int total = first;
  for (int calls = 0; calls < 100 && total < sent; ++calls) total += receiver->Drain(handle, bad);
  EXPECT_EQ(total, sent);
  EXPECT_EQ(messages, sent);
}

// H20: an unknown OSC address, verb or preset of 60 KB was echoed whole (a 60,104-byte reply).
// Errors quote at most 80 bytes of what they refuse.
TEST(OscRequest, ErrorsQuoteAtMost80BytesOfWhatTheyRefuse) {
  const std::string huge(60000, 'x');
  auto error = [](std::string_view path, std::span<const OscArg> args) {
    try {
      ParseOscRequest(path, args, 2);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string address = "/" + huge;
  std::string e = error(address, {});
  EXPECT_NE(e.find("unknown address"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  e = error("/msd/" + huge, {});
  EXPECT_NE(e.find("unknown message"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 400u);
  const OscArg preset[] = {{'s', 0, huge}};
  e = error("/preset", preset);
  EXPECT_NE(e.find("is longer than 4096 bytes"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  e = error("/integrator", preset);
  EXPECT_LT(e.size(), 300u);
}

}  // namespace
}  // namespace msd::host
