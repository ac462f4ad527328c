// One LCM instance: the URL it talks on, and the multicast-route check that turns
// LCM's silent failure on a host without a multicast route into an error naming the fix.
#pragma once

#include <lcm/lcm.h>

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
  // Checks the multicast route, then creates the LCM instance. Throws TransportError.
  explicit Transport(const std::string& url);
  ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  lcm_t* lcm() const noexcept { return lcm_; }
  const std::string& url() const noexcept { return url_; }
  int fileno() const noexcept { return lcm_get_fileno(lcm_); }

  // Handles every message already waiting, or waits up to timeout_ms for one.
  // Returns the number of messages handled, or -1 on an LCM error. With `also` (a
  // descriptor, e.g. Ers7Body::frame_fd) the wait ends as well when `also` is readable;
  // `also` is not read.
  int handle(int timeout_ms, int also = -1) noexcept;

 private:
  std::string url_;
  lcm_t* lcm_ = nullptr;
};

}  // namespace klopfdog::bridge
