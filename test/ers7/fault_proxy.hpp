// A loopback TCP proxy between the PC and the robot that works frame by frame, as a
// lossy Wi-Fi (or an attacker on it) would: it can drop, duplicate, delay and reorder
// whole frames in either direction, black-hole the link (a cut: nothing passes, the
// sockets stay open, as when the dog walks out of range), splice bytes from third
// parties into either stream, and it keeps a copy of every frame going to the robot
// (for replays). One thread; bytes that are not frames pass through untouched.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "robot_client.hpp"
#include "wire.hpp"

namespace klopfdog::test {

struct Faults {
  double drop = 0.0;                   // probability per frame
  double duplicate = 0.0;              // probability per frame: sent twice
  double reorder = 0.0;                // probability per frame: held back and sent after the next one
  std::chrono::milliseconds delay{0};  // every frame, in order
};

struct ProxyCounts {
  long frames = 0, dropped = 0, duplicated = 0, reordered = 0;
};

class FaultProxy {
 public:
  using Bytes = std::vector<std::uint8_t>;
  using Clock = std::chrono::steady_clock;

  explicit FaultProxy(int upstream_port) : upstream_port_(upstream_port) {
    listen_fd_ = listen_loopback(&port_);
    inject_fd_ = listen_loopback(&inject_port_);
    thread_ = std::thread([this] { run(); });
  }
  ~FaultProxy() {
    running_ = false;
    thread_.join();
    close_pair();
    for (int fd : injectors_) ::close(fd);
    ::close(listen_fd_);
    ::close(inject_fd_);
  }
  int port() const { return port_; }
  int injection_port() const { return inject_port_; }  // bytes sent here go to the robot
  void set_upstream(int port) { upstream_port_ = port; }
  void set_faults(const Faults& to_robot, const Faults& to_pc) {
    std::lock_guard lock(mutex_);
    ways_[0].faults = to_robot;
    ways_[1].faults = to_pc;
  }
  void cut() { cut_ = true; }
  void restore() { cut_ = false; }
  void drop_connections() { drop_requested_ = true; }
  void inject_to_robot(const Bytes& bytes) { inject(0, bytes); }
  void inject_to_pc(const Bytes& bytes) { inject(1, bytes); }
  std::vector<Bytes> captured_to_robot() {
    std::lock_guard lock(mutex_);
    return captured_;
  }
  ProxyCounts counts(int way) {
    std::lock_guard lock(mutex_);
    return ways_[way].counts;
  }

 private:
  struct Way {  // 0: PC -> robot, 1: robot -> PC
    Faults faults;
    Bytes input;
    std::deque<std::pair<Clock::time_point, Bytes>> output;
    Bytes held;  // a frame held back for reordering
    ProxyCounts counts;
  };

  static int listen_loopback(int* port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::listen(fd, 4);
    socklen_t length = sizeof address;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    *port = ntohs(address.sin_port);
    return fd;
  }

  void inject(int way, const Bytes& bytes) {
    std::lock_guard lock(mutex_);
    ways_[way].output.emplace_back(Clock::now(), bytes);
  }

  void close_pair() {
    if (pc_fd_ >= 0) ::close(pc_fd_);
    if (robot_fd_ >= 0) ::close(robot_fd_);
    pc_fd_ = robot_fd_ = -1;
    std::lock_guard lock(mutex_);
    for (Way& w : ways_) {
      w.input.clear();
      w.output.clear();
      w.held.clear();
    }
  }

  void accept_pc() {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK);
    if (fd < 0) return;
    close_pair();
    pc_fd_ = fd;
    if (cut_) return;  // out of range: the PC's connection goes nowhere
    robot_fd_ = connect_loopback(upstream_port_);
    if (robot_fd_ < 0) return close_pair();
    fcntl(robot_fd_, F_SETFL, O_NONBLOCK);
  }

  // Splits the way's input into frames and queues each, with its faults.
  void take(int way, Clock::time_point now) {
    std::lock_guard lock(mutex_);
    Way& w = ways_[way];
    std::size_t at = 0;
    while (at < w.input.size()) {
      protocol::FrameView v{};
      const int left = static_cast<int>(w.input.size() - at);
      const auto r = protocol::parse_frame(w.input.data() + at, left, &v);
      if (r == protocol::kNeedMore) break;
      const int size =
          r == protocol::kParsed ? v.frame_size : protocol::resync_offset(w.input.data() + at, left);
      Bytes frame(w.input.begin() + static_cast<std::ptrdiff_t>(at),
                  w.input.begin() + static_cast<std::ptrdiff_t>(at + size));
      at += static_cast<std::size_t>(size);
      if (cut_) continue;
      if (way == 0) captured_.push_back(frame);
      queue(w, std::move(frame), now);
    }
    w.input.erase(w.input.begin(), w.input.begin() + static_cast<std::ptrdiff_t>(at));
  }

  void queue(Way& w, Bytes frame, Clock::time_point now) {
    std::uniform_real_distribution<double> chance(0.0, 1.0);
    ++w.counts.frames;
    if (chance(random_) < w.faults.drop) return void(++w.counts.dropped);
    const auto due = now + w.faults.delay;
    if (w.held.empty() && chance(random_) < w.faults.reorder) {
      w.held = std::move(frame);
      ++w.counts.reordered;
      return;
    }
    const int copies = chance(random_) < w.faults.duplicate ? 2 : 1;
    w.counts.duplicated += copies - 1;
    for (int i = 0; i < copies; ++i) w.output.emplace_back(due, frame);
    if (!w.held.empty()) w.output.emplace_back(due, std::exchange(w.held, {}));
  }

  void send_due(int way, int fd, Clock::time_point now) {
    std::lock_guard lock(mutex_);
    Way& w = ways_[way];
    while (!w.output.empty() && w.output.front().first <= now && fd >= 0) {
      if (!cut_) ::send(fd, w.output.front().second.data(), w.output.front().second.size(), MSG_NOSIGNAL);
      w.output.pop_front();
    }
  }

  bool pump(int from, int way) {
    std::uint8_t buffer[65536];
    const ssize_t n = ::recv(from, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) return false;
    if (n > 0) {
      std::lock_guard lock(mutex_);
      ways_[way].input.insert(ways_[way].input.end(), buffer, buffer + n);
    }
    return true;
  }

  void run() {
    while (running_) {
      if (drop_requested_.exchange(false)) close_pair();
      std::vector<pollfd> fds = {
          {listen_fd_, POLLIN, 0}, {inject_fd_, POLLIN, 0}, {pc_fd_, POLLIN, 0}, {robot_fd_, POLLIN, 0}};
      for (int fd : injectors_) fds.push_back({fd, POLLIN, 0});
      ::poll(fds.data(), fds.size(), 2);
      if (fds[0].revents & POLLIN) accept_pc();
      if (fds[1].revents & POLLIN) {
        const int fd = ::accept4(inject_fd_, nullptr, nullptr, SOCK_NONBLOCK);
        if (fd >= 0) injectors_.push_back(fd);
      }
      const auto now = Clock::now();
      if (pc_fd_ >= 0 && (fds[2].revents & (POLLIN | POLLHUP | POLLERR)) && !pump(pc_fd_, 0)) close_pair();
      if (robot_fd_ >= 0 && (fds[3].revents & (POLLIN | POLLHUP | POLLERR)) && !pump(robot_fd_, 1))
        close_pair();
      for (std::size_t i = 4; i < fds.size(); ++i) {
        if (!(fds[i].revents & (POLLIN | POLLHUP))) continue;
        std::uint8_t buffer[4096];
        const ssize_t n = ::recv(fds[i].fd, buffer, sizeof buffer, MSG_DONTWAIT);
        if (n > 0) inject(0, Bytes(buffer, buffer + n));
      }
      take(0, now);
      take(1, now);
      send_due(0, robot_fd_, now);
      send_due(1, pc_fd_, now);
    }
  }

  std::atomic<int> upstream_port_;
  int port_ = 0, inject_port_ = 0;
  int listen_fd_ = -1, inject_fd_ = -1, pc_fd_ = -1, robot_fd_ = -1;
  std::vector<int> injectors_;
  std::atomic<bool> running_{true}, cut_{false}, drop_requested_{false};
  std::mutex mutex_;
  Way ways_[2];
  std::vector<Bytes> captured_;
  std::mt19937 random_{12345};
  std::thread thread_;
};

}  // namespace klopfdog::test
