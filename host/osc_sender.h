// The OSC output thread (docs/osc.md): takes the frames the audio thread wrote into the
// OscStream ring and sends each as a bundle, /msd/tick ,i N first and then one message per
// element; a bundle over 60 KB is split into several, each starting with the same tick.
// Stream frames go to --osc-out; a query's answer to --osc-out, or back to its sender.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "host/osc_stream.h"

namespace msd::host {

class OscSender {
 public:
  // Control thread. `out` is HOST:PORT or empty. Throws HostError for a bad address.
  OscSender(OscStream& stream, const std::string& out);
  ~OscSender();  // stops the thread
  void Stop();   // sends what is left in the ring, then joins the thread
  OscSender(const OscSender&) = delete;
  OscSender& operator=(const OscSender&) = delete;

  // Any thread.
  std::uint64_t BundlesSent() const { return sent_.load(std::memory_order_relaxed); }
  std::uint64_t SendErrors() const { return errors_.load(std::memory_order_relaxed); }
  const std::string& OutHost() const { return host_; }
  const std::string& OutPort() const { return port_; }

 private:
  void Run();
  void Send(const OscFrame& frame);

  OscStream& stream_;
  std::string host_, port_;
  void* out_ = nullptr;  // lo_address of --osc-out, made and used on the sender thread
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> sent_{0}, errors_{0};
  std::thread thread_;
};

// Control thread: sends /msd/error ,s TEXT to host:port (nothing when host is empty).
void SendOscErrorTo(const char* host, const char* port, const std::string& text);

// Splits "HOST:PORT"; throws HostError "--osc-out: ..." when it is not that.
void SplitHostPort(const std::string& text, std::string& host, std::string& port);

}  // namespace msd::host
