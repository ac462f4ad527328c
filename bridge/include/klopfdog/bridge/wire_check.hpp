// Checks an encoded message's strings and arrays before LCM's generated decode sees
// it. That decode reads a string's length and hands length - 1 to std::string (a
// length of 0 or less throws, INT32_MIN overflows an int) and an array's count
// straight to std::vector::resize (a negative count throws, a large one allocates
// before the bytes behind it are counted). The walk reads each type's lengths in
// the order its decode does and refuses a string that does not fit the bytes left
// and an array beyond the capacity prepare() reserved, so the decode that follows
// neither throws nor grows a message beyond a bounded size, and an accepted message
// encodes back to the very bytes it came in.
//
// The walks mirror the field order of bridge/lcmtypes/*.lcm: a field added there
// needs its line here (the round trips in test_bridge_messages fail otherwise).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/lcmt_link_health.hpp"
#include "klopfdog/lcmt_sensor_sample.hpp"

namespace klopfdog::bridge {

enum class WireShape { kFits, kCorrupt, kOverCapacity };

class WireWalk {
 public:
  // `data` starts with the 8-byte fingerprint, which decode_checked has checked.
  WireWalk(const void* data, std::size_t size) noexcept
      : bytes_(static_cast<const std::uint8_t*>(data)), size_(size) {
    skip(8);
  }

  void skip(std::size_t count) noexcept {
    if (shape_ != WireShape::kFits) return;
    if (count > size_ - at_) {
      shape_ = WireShape::kCorrupt;
      return;
    }
    at_ += count;
  }

  // An int32 length that counts the terminating NUL, then that many bytes: the
  // text, which holds no NUL (a C reader of the log would cut it there, and the
  // decoded string would encode shorter), and the NUL.
  void string() noexcept {
    const std::int64_t length = big_endian(4, true);
    if (shape_ != WireShape::kFits) return;
    if (length < 1) shape_ = WireShape::kCorrupt;
    const std::size_t start = at_;
    skip(static_cast<std::size_t>(length));
    if (shape_ != WireShape::kFits) return;
    const auto text = static_cast<std::size_t>(length) - 1;
    if (bytes_[start + text] != 0 || std::memchr(bytes_ + start, 0, text) != nullptr)
      shape_ = WireShape::kCorrupt;
  }
  void strings(int count) noexcept {
    for (int i = 0; i < count && shape_ == WireShape::kFits; ++i) string();
  }

  // An int16 array count (an int32 one with `width` 4); one above `capacity` stops the walk.
  int count(int capacity, std::size_t width = 2) noexcept {
    const std::int64_t value = big_endian(width, true);
    if (shape_ != WireShape::kFits) return 0;
    if (value < 0) shape_ = WireShape::kCorrupt;
    if (value > capacity) shape_ = WireShape::kOverCapacity;
    return shape_ == WireShape::kFits ? static_cast<int>(value) : 0;
  }

  WireShape shape() const noexcept { return shape_; }
  std::size_t walked() const noexcept { return at_; }  // bytes, the fingerprint included

 private:
  std::int64_t big_endian(std::size_t width, bool is_signed) noexcept {
    const std::size_t start = at_;
    skip(width);
    if (shape_ != WireShape::kFits) return 0;
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < width; ++i) value = (value << 8) | bytes_[start + i];
    const std::uint64_t sign = std::uint64_t{1} << (8 * width - 1);
    if (is_signed && (value & sign))
      return static_cast<std::int64_t>(value) - static_cast<std::int64_t>(sign << 1);
    return static_cast<std::int64_t>(value);
  }

  const std::uint8_t* bytes_;
  std::size_t size_;
  std::size_t at_ = 0;
  WireShape shape_ = WireShape::kFits;
};

// Sizes on the wire: int8_t and boolean 1, int16_t 2, int32_t 4, int64_t and double 8.
inline constexpr std::size_t kSensorSampleBytes = 18 * 8 + 3 * 8 + 4 + 4 * 4 + 1 + 3 * 8;

inline void walk(const lcmt_sensor_sample*, WireWalk& w) noexcept { w.skip(kSensorSampleBytes); }

inline void walk(const lcmt_sensor_frame*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8 + 1 + 4 * kSensorSampleBytes + 1 + 3 * 8 + 1 + 1 + 1 + 8 * 8);
  w.strings(8);  // stimulus_names
}

inline void walk(const lcmt_action_command*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8 + 8 + 1);
  w.string();  // action_name
}

inline void walk(const lcmt_action_event*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 1 + 1);
  w.string();  // action_name
  w.skip(1);
  w.string();  // reason_name
  w.skip(8);
}

inline void walk(const lcmt_stimulus_event*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8);
  w.string();  // input
  w.skip(1 + 8 + 8);
}

inline void walk(const lcmt_trainer_command*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 1);
  w.string();  // sensor
  w.skip(3 * 8);
  w.string();  // note
}

inline void walk(const lcmt_heartbeat*, WireWalk& w) noexcept {
  w.skip(8 + 4);
  w.string();             // process
  w.skip(1 + 5 * 8 + 1);  // state, four counters and publish_failures, watchdog
  w.string();             // text
}

inline void walk(const lcmt_link_health*, WireWalk& w) noexcept {
  w.skip(8 + 4);
  w.string();  // robot
  w.skip(1 + 2 * 8 + 8 * 8 + 8 + 4 + 8 + 4);
  w.string();  // text
}

inline void walk(const lcmt_brain_state*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8 + 8);
  w.string();  // model
  w.skip(1);
  const int inputs = w.count(core::kMaxInputs);
  w.strings(inputs);
  w.skip(8 * static_cast<std::size_t>(inputs));
  const int neurons = w.count(core::kMaxNeurons);
  w.strings(neurons);
  w.skip(8 * static_cast<std::size_t>(neurons));
  w.skip(3 * 8 * static_cast<std::size_t>(neurons) *
         static_cast<std::size_t>(inputs));  // three weight matrices
  w.skip(2);
  w.string();  // selected_action
}

inline void walk(const lcmt_brain_select*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8);
  w.string();  // set
  w.skip(1);
  w.string();  // action
}

inline void walk(const lcmt_brain_installed*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 8 + 8 + 1);
  w.strings(2);  // reason, set
  w.skip(1);
  w.strings(3);  // action, config, us
}

inline void walk(const lcmt_camera_image*, WireWalk& w) noexcept {
  w.skip(8 + 4 + 2 + 2);
  w.string();                                                          // format
  w.skip(static_cast<std::size_t>(w.count(kCameraImageMaxBytes, 4)));  // size, then the bytes
}

// How `size` bytes of a Message (fingerprint first) would decode.
template <class Message>
WireShape wire_shape(const void* data, std::size_t size, std::size_t* walked = nullptr) noexcept {
  WireWalk w(data, size);
  walk(static_cast<const Message*>(nullptr), w);
  if (walked) *walked = w.walked();
  return w.shape();
}

}  // namespace klopfdog::bridge
