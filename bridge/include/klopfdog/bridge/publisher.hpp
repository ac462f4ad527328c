// Publishes messages without allocating. LCM 1.3's templated lcm::LCM::publish()
// allocates a buffer on every call; this encodes with the generated encode() into a
// buffer reserved once and publishes the raw bytes. Failures are counted: the
// process reports them in its heartbeat.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "klopfdog/bridge/transport.hpp"

namespace klopfdog::bridge {

class Publisher {
 public:
  static constexpr std::size_t kDefaultCapacity = 64 * 1024;

  explicit Publisher(Transport& transport, std::size_t capacity = kDefaultCapacity)
      : transport_(transport), buffer_(capacity) {}

  // Encodes `message` and publishes it on `channel`. Returns false (and counts a
  // failure) when it does not fit the buffer or LCM refuses it. Never allocates.
  template <class Message>
  bool publish(const std::string& channel, const Message& message) noexcept {
    const int size = encode(message);
    if (size < 0 || !transport_.publish(channel, buffer_.data(), static_cast<std::size_t>(size))) {
      ++failures_;
      return false;
    }
    return true;
  }

  // Encodes into the buffer only; returns the size, or -1 when it does not fit.
  template <class Message>
  int encode(const Message& message) noexcept {
    return message.encode(buffer_.data(), 0, static_cast<int>(buffer_.size()));
  }
  const std::uint8_t* data() const noexcept { return buffer_.data(); }

  long long failures() const noexcept { return failures_; }

 private:
  Transport& transport_;
  std::vector<std::uint8_t> buffer_;
  long long failures_ = 0;
};

}  // namespace klopfdog::bridge
