// Where messages travel. `Transport` is the interface the bridge's publishers and
// inboxes use; `LcmTransport` is LCM: UDP multicast between processes (the real path,
// with the multicast-route check that turns LCM's silent failure on a host without a
// route into an error naming the fix), or `memq://`, LCM's in-process queue, on which
// unit tests run body and brain in one process without touching the network.
#pragma once

#include <lcm/lcm.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace klopfdog::bridge {

// Traffic never leaves the host: ttl=0.
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The URL to use: `option` (from --lcm-url) when given, else $LCM_DEFAULT_URL, else kDefaultLcmUrl.
std::string resolve_lcm_url(const std::string& option);

// For a udpm:// URL: an explanation when the host has no route to its multicast
// group, naming the fix (`ip route add 224.0.0.0/4 dev lo`); "" when it has one
// or the URL is not udpm.
std::string multicast_route_problem(const std::string& url);

class Transport {
 public:
  // Called with each message's raw bytes on a subscribed channel; must not throw.
  using Receiver = void (*)(const void* data, std::size_t size, void* context);
  struct Subscription;

  virtual ~Transport() = default;
  virtual const std::string& url() const noexcept = 0;
  // Sends `size` bytes on `channel`; false when the transport refuses them.
  virtual bool publish(const std::string& channel, const void* data, std::size_t size) noexcept = 0;
  // Hears exactly `channel` until unsubscribed. Throws TransportError.
  virtual Subscription* subscribe(const std::string& channel, Receiver receiver, void* context) = 0;
  virtual void unsubscribe(Subscription* subscription) noexcept = 0;
  // Handles every message already waiting, or waits up to timeout_ms for one.
  // Returns the number of messages handled, or -1 on an error. With `also` (a
  // descriptor, e.g. Ers7Body::frame_fd) the wait ends as well when `also` is readable;
  // `also` is not read.
  virtual int handle(int timeout_ms, int also = -1) noexcept = 0;
};

class LcmTransport final : public Transport {
 public:
  // Checks the multicast route (udpm://), then creates the LCM instance. Throws TransportError.
  explicit LcmTransport(const std::string& url);
  ~LcmTransport() override;
  LcmTransport(const LcmTransport&) = delete;
  LcmTransport& operator=(const LcmTransport&) = delete;

  const std::string& url() const noexcept override { return url_; }
  bool publish(const std::string& channel, const void* data, std::size_t size) noexcept override;
  Subscription* subscribe(const std::string& channel, Receiver receiver, void* context) override;
  void unsubscribe(Subscription* subscription) noexcept override;
  int handle(int timeout_ms, int also = -1) noexcept override;

  // For what LCM does beyond channels of klopfdog's types (e.g. a recorder of every channel).
  lcm_t* lcm() const noexcept { return lcm_; }

 private:
  std::string url_;
  lcm_t* lcm_ = nullptr;
};

}  // namespace klopfdog::bridge
