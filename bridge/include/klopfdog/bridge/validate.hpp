// What a well-formed message of each type looks like. validate() returns nullptr
// for a good message, or a fixed text naming the first problem (no allocation).
// prepare() shapes a message once, before it is ever decoded into, so that
// steady-state decoding finds every string and array already big enough.
#pragma once

#include <cstddef>

#include "klopfdog/lcmt_action_command.hpp"
#include "klopfdog/lcmt_action_event.hpp"
#include "klopfdog/lcmt_brain_installed.hpp"
#include "klopfdog/lcmt_brain_select.hpp"
#include "klopfdog/lcmt_brain_state.hpp"
#include "klopfdog/lcmt_camera_image.hpp"
#include "klopfdog/lcmt_heartbeat.hpp"
#include "klopfdog/lcmt_link_health.hpp"
#include "klopfdog/lcmt_sensor_frame.hpp"
#include "klopfdog/lcmt_sensor_sample.hpp"
#include "klopfdog/lcmt_stimulus_event.hpp"
#include "klopfdog/lcmt_trainer_command.hpp"

namespace klopfdog::bridge {

// Names in messages are short; strings are reserved to this so decoding a name never allocates.
inline constexpr std::size_t kNameCapacity = 32;
inline constexpr std::size_t kTextCapacity = 256;
inline constexpr int kCameraImageMaxBytes = 60000;  // a camera picture's JPEG, bytes

// Every message type, with the largest encoding of it a receiver accepts: anything
// bigger is dropped before decoding. Generous: a sensor frame encodes to about 1 200
// bytes; a brain state holds the largest brain (core::kMaxInputs x core::kMaxNeurons),
// which prepare() reserves for; a sensor sample is never published alone and is
// checked as the part of a sensor frame it is (221 bytes); a camera picture is a JPEG of
// at most 60 000 bytes.
// clang-format off
#define KLOPFDOG_MESSAGE_TYPES(X)                                                 \
  X(lcmt_sensor_frame, 4096)                                                      \
  X(lcmt_action_command, 256) X(lcmt_action_event, 256)                           \
  X(lcmt_stimulus_event, 256) X(lcmt_trainer_command, 1024)                       \
  X(lcmt_heartbeat, 1024) X(lcmt_brain_state, 64 * 1024)                          \
  X(lcmt_brain_select, 256) X(lcmt_brain_installed, 1024)                         \
  X(lcmt_sensor_sample, 256) X(lcmt_link_health, 1024)                           \
  X(lcmt_camera_image, 64 * 1024)
// clang-format on

template <class Message>
struct MaxBytes;

// For each type: its MaxBytes, validate() and prepare().
#define KLOPFDOG_DECLARE_MESSAGE(Type, max_bytes)     \
  template <>                                         \
  struct MaxBytes<Type> {                             \
    static constexpr std::size_t value = max_bytes;   \
  };                                                  \
  const char* validate(const Type& message) noexcept; \
  void prepare(Type& message);
KLOPFDOG_MESSAGE_TYPES(KLOPFDOG_DECLARE_MESSAGE)
#undef KLOPFDOG_DECLARE_MESSAGE

// A study's trial mark rides on STUDY_TRIAL as a trainer command of which only the time
// and the note are read; its kind and sensor are not checked (session logs written before
// 2026-12-16 carry the last press's sensor there).
const char* validate_study_mark(const lcmt_trainer_command& message) noexcept;

}  // namespace klopfdog::bridge
