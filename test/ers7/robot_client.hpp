// A PC's side of the wire protocol for tests, over a real loopback TCP socket: the
// handshake (PcSession), sealed commands and heartbeats, raw bytes for forgeries, and
// every frame the robot sends, checked and sorted. Single-threaded; the caller drives
// the robot (the emulated dog's cycle) between calls.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <functional>
#include <span>
#include <vector>

#include "klopfdog/ers7_link/ers7_body.hpp"
#include "openssl_mac.hpp"
#include "pc_session.hpp"

namespace klopfdog::test {

inline std::vector<std::uint8_t> test_key(std::uint8_t seed = 7) {
  std::vector<std::uint8_t> key(32);
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(seed * 31 + i * 17);
  return key;
}

inline int connect_loopback(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  const int yes = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  return fd;
}

class RobotClient {
 public:
  struct Received {
    std::vector<openr::LinkSensorFrame> sensors;
    std::vector<protocol::Health> health;
    std::vector<actions::ActionEvent> events;
    std::vector<protocol::Pong> pongs;
    long camera_chunks = 0;
    long rejected = 0;
    bool closed = false;
  };

  // `builtin_mac`: the robot's own HMAC instead of OpenSSL's, which allocates per MAC (for allocation tests).
  RobotClient(int port, std::vector<std::uint8_t> key, bool builtin_mac = false)
      : fd_(connect_loopback(port)),
        session_(key, builtin_mac ? static_cast<const protocol::MacFunction&>(builtin_) : openssl_) {}
  ~RobotClient() {
    if (fd_ >= 0) close(fd_);
  }
  bool connected() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  // Runs the handshake, calling `run_robot` (one robot cycle) while waiting for each answer.
  bool handshake(const std::function<void()>& run_robot, int camera_fps = 0, int camera_scale = 2) {
    send_raw(frame_.data(), session_.hello(frame_, camera_fps, camera_scale));
    if (!await(run_robot, [&](const protocol::FrameView& v) {
          if (v.type != protocol::kChallenge) return false;
          const int size = session_.answer_challenge(v, frame_);
          if (size > 0) send_raw(frame_.data(), size);
          return size > 0;
        })) {
      return false;
    }
    return await(run_robot,
                 [&](const protocol::FrameView& v) { return session_.accept_welcome(v, welcome_); });
  }
  const protocol::Welcome& welcome() const { return welcome_; }

  std::vector<std::uint8_t> command_bytes(actions::Action action,
                                          openr::LinkCommandKind kind = openr::kCommandAction) {
    protocol::Command command{};
    command.command.kind = kind;
    command.command.action = action;
    const int size = session_.seal_command(command, frame_);
    return {frame_.begin(), frame_.begin() + size};
  }
  void command(actions::Action action, openr::LinkCommandKind kind = openr::kCommandAction) {
    const auto bytes = command_bytes(action, kind);
    send_raw(bytes.data(), static_cast<int>(bytes.size()));
  }
  // Seals and sends without allocating (with the builtin MAC).
  void send_command(actions::Action action) {
    protocol::Command command{};
    command.command.kind = openr::kCommandAction;
    command.command.action = action;
    send_raw(frame_.data(), session_.seal_command(command, frame_));
  }
  // Reads and discards whatever has arrived, without allocating; returns the bytes.
  long drain() {
    static std::uint8_t buffer[65536];
    long total = 0;
    for (ssize_t n; (n = recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT)) > 0;) total += n;
    return total;
  }
  void heartbeat(std::uint64_t stamp = 1) {
    send_raw(frame_.data(), session_.seal_heartbeat({stamp}, frame_));
  }
  void send_raw(const std::uint8_t* data, int size) {
    if (size > 0) ::send(fd_, data, static_cast<std::size_t>(size), MSG_NOSIGNAL);
  }

  // Everything that has arrived, authenticated and decoded.
  Received receive() {
    Received out;
    take_input(out.closed);
    each_frame([&](const protocol::FrameView& v) {
      if (session_.open(v) != ers7_link::Verdict::kAccepted) return ++out.rejected, false;
      openr::LinkSensorFrame sensor;
      protocol::Health health;
      actions::ActionEvent event;
      protocol::Pong pong;
      protocol::CameraChunk chunk;
      if (protocol::decode_sensor(v, &sensor))
        out.sensors.push_back(sensor);
      else if (protocol::decode_health(v, &health))
        out.health.push_back(health);
      else if (protocol::decode_event(v, &event))
        out.events.push_back(event);
      else if (protocol::decode_pong(v, &pong))
        out.pongs.push_back(pong);
      else if (protocol::decode_camera_chunk(v, &chunk))
        ++out.camera_chunks;
      return false;
    });
    return out;
  }
  // True when the robot has closed the connection (after up to `wait_ms` of the robot running).
  bool closed_by_robot(const std::function<void()>& run_robot, int cycles = 20) {
    for (int i = 0; i < cycles; ++i) {
      run_robot();
      bool closed = false;
      take_input(closed);
      if (closed) return true;
    }
    return false;
  }

 private:
  bool await(const std::function<void()>& run_robot,
             const std::function<bool(const protocol::FrameView&)>& done) {
    for (int i = 0; i < 60; ++i) {
      run_robot();
      bool closed = false;
      take_input(closed);
      bool finished = false;
      each_frame([&](const protocol::FrameView& v) { return finished = finished || done(v); });
      if (finished) return true;
      if (closed) return false;
    }
    return false;
  }
  void take_input(bool& closed) {
    pollfd p{fd_, POLLIN, 0};
    while (poll(&p, 1, 1) > 0) {
      std::uint8_t buffer[16384];
      const ssize_t n = recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n <= 0) {
        closed = n == 0;
        return;
      }
      input_.insert(input_.end(), buffer, buffer + n);
    }
  }
  // Calls `handle` on each whole frame until it returns true; keeps the rest.
  void each_frame(const std::function<bool(const protocol::FrameView&)>& handle) {
    std::size_t at = 0;
    while (at < input_.size()) {
      protocol::FrameView v{};
      const int left = static_cast<int>(input_.size() - at);
      const auto result = protocol::parse_frame(input_.data() + at, left, &v);
      if (result == protocol::kNeedMore) break;
      if (result != protocol::kParsed) {
        at += static_cast<std::size_t>(protocol::resync_offset(input_.data() + at, left));
        continue;
      }
      at += static_cast<std::size_t>(v.frame_size);
      if (handle(v)) break;
    }
    input_.erase(input_.begin(), input_.begin() + static_cast<std::ptrdiff_t>(at));
  }

  int fd_;
  ers7_link::OpenSslMac openssl_;
  protocol::BuiltinMac builtin_;
  ers7_link::PcSession session_;
  ers7_link::Frame frame_{};
  protocol::Welcome welcome_{};
  std::vector<std::uint8_t> input_;
};

}  // namespace klopfdog::test
