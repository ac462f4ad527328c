#include "klopfdog/bridge/transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace klopfdog::bridge {

std::string resolve_lcm_url(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("LCM_DEFAULT_URL"); env && *env) return env;
  return kDefaultLcmUrl;
}

namespace {

// "udpm://239.255.76.67:7667?ttl=0" -> "239.255.76.67"; "" when not udpm.
std::string udpm_group(const std::string& url) {
  const std::string scheme = "udpm://";
  if (url.rfind(scheme, 0) != 0) return "";
  const auto end = url.find_first_of(":?", scheme.size());
  return url.substr(scheme.size(), end == std::string::npos ? std::string::npos : end - scheme.size());
}

}  // namespace

std::string multicast_route_problem(const std::string& url) {
  const std::string group = udpm_group(url);
  if (group.empty()) return "";
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(7667);
  if (inet_pton(AF_INET, group.c_str(), &address.sin_addr) != 1)
    return "bad multicast address '" + group + "' in " + url;
  // connect() on a UDP socket sends nothing: it only asks the kernel for a route.
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return std::string("cannot create a UDP socket: ") + std::strerror(errno);
  const int result = ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address);
  const int error = errno;
  ::close(fd);
  if (result == 0) return "";
  return "no route to the LCM multicast group " + group + " (" + std::strerror(error) +
         "). Add one for the loopback interface, as root: ip route add 224.0.0.0/4 dev lo";
}

struct Transport::Subscription {
  Receiver receiver;
  void* context;
  lcm_subscription_t* lcm = nullptr;

  static void on_message(const lcm_recv_buf_t* buffer, const char*, void* self) {
    const auto& s = *static_cast<Subscription*>(self);
    s.receiver(buffer->data, buffer->data_size, s.context);
  }
};

LcmTransport::LcmTransport(const std::string& url) : url_(url) {
  if (const auto problem = multicast_route_problem(url_); !problem.empty()) throw TransportError(problem);
  lcm_ = lcm_create(url_.c_str());
  if (!lcm_) {
    throw TransportError("LCM cannot open " + url_ +
                         " (if this host has no multicast route: ip route add 224.0.0.0/4 dev lo)");
  }
}

LcmTransport::~LcmTransport() {
  if (lcm_) lcm_destroy(lcm_);
}

bool LcmTransport::publish(const std::string& channel, const void* data, std::size_t size) noexcept {
  return lcm_publish(lcm_, channel.c_str(), data, static_cast<unsigned>(size)) == 0;
}

Transport::Subscription* LcmTransport::subscribe(const std::string& channel, Receiver receiver,
                                                 void* context) {
  auto* subscription = new Subscription{receiver, context};
  subscription->lcm = lcm_subscribe(lcm_, channel.c_str(), &Subscription::on_message, subscription);
  if (!subscription->lcm) {
    delete subscription;
    throw TransportError("cannot subscribe to " + channel);
  }
  return subscription;
}

void LcmTransport::unsubscribe(Subscription* subscription) noexcept {
  if (!subscription) return;
  lcm_unsubscribe(lcm_, subscription->lcm);
  delete subscription;
}

int LcmTransport::handle(int timeout_ms, int also) noexcept {
  int handled = 0;
  const int fd = lcm_get_fileno(lcm_);
  for (int wait_ms = timeout_ms;; wait_ms = 0) {
    fd_set readable;
    FD_ZERO(&readable);
    FD_SET(fd, &readable);
    if (also >= 0) FD_SET(also, &readable);
    timeval timeout{wait_ms / 1000, (wait_ms % 1000) * 1000};
    const int ready = ::select(std::max(fd, also) + 1, &readable, nullptr, nullptr, &timeout);
    if (ready < 0) return errno == EINTR ? handled : -1;
    if (!FD_ISSET(fd, &readable)) return handled;  // timed out, or `also` is readable
    if (lcm_handle(lcm_) != 0) return -1;
    ++handled;
  }
}

}  // namespace klopfdog::bridge
