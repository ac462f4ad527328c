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

// The largest encoded message of each type a receiver accepts; anything bigger is
// dropped before decoding. Generous: a sensor frame encodes to about 1 200 bytes.
template <class Message>
struct MaxBytes;
template <>
struct MaxBytes<lcmt_sensor_frame> {
  static constexpr std::size_t value = 4096;
};
template <>
struct MaxBytes<lcmt_action_command> {
  static constexpr std::size_t value = 256;
};
template <>
struct MaxBytes<lcmt_action_event> {
  static constexpr std::size_t value = 256;
};
template <>
struct MaxBytes<lcmt_stimulus_event> {
  static constexpr std::size_t value = 256;
};
template <>
struct MaxBytes<lcmt_trainer_command> {
  static constexpr std::size_t value = 1024;
};
template <>
struct MaxBytes<lcmt_heartbeat> {
  static constexpr std::size_t value = 1024;
};
template <>
struct MaxBytes<lcmt_brain_state> {
  static constexpr std::size_t value = 64 * 1024;
};
template <>
struct MaxBytes<lcmt_brain_select> {
  static constexpr std::size_t value = 256;
};
template <>
struct MaxBytes<lcmt_brain_installed> {
  static constexpr std::size_t value = 1024;
};
// Never published alone; checked here as the part of a sensor frame it is (221 bytes).
template <>
struct MaxBytes<lcmt_sensor_sample> {
  static constexpr std::size_t value = 256;
};
template <>
struct MaxBytes<lcmt_link_health> {
  static constexpr std::size_t value = 1024;
};

const char* validate(const lcmt_sensor_frame& message) noexcept;
const char* validate(const lcmt_action_command& message) noexcept;
const char* validate(const lcmt_action_event& message) noexcept;
const char* validate(const lcmt_stimulus_event& message) noexcept;
const char* validate(const lcmt_trainer_command& message) noexcept;
// A study's trial mark rides on STUDY_TRIAL as a trainer command of which only the time
// and the note are read; its kind and sensor are not checked (session logs written before
// 2026-12-16 carry the last press's sensor there).
const char* validate_study_mark(const lcmt_trainer_command& message) noexcept;
const char* validate(const lcmt_heartbeat& message) noexcept;
const char* validate(const lcmt_brain_state& message) noexcept;
const char* validate(const lcmt_brain_select& message) noexcept;
const char* validate(const lcmt_brain_installed& message) noexcept;
const char* validate(const lcmt_sensor_sample& message) noexcept;
const char* validate(const lcmt_link_health& message) noexcept;

void prepare(lcmt_sensor_frame& message);
void prepare(lcmt_action_command& message);
void prepare(lcmt_action_event& message);
void prepare(lcmt_stimulus_event& message);
void prepare(lcmt_trainer_command& message);
void prepare(lcmt_heartbeat& message);
// Reserves for the largest brain (core::kMaxInputs x core::kMaxNeurons).
void prepare(lcmt_brain_state& message);
void prepare(lcmt_brain_select& message);
void prepare(lcmt_brain_installed& message);
void prepare(lcmt_sensor_sample& message);
void prepare(lcmt_link_health& message);

}  // namespace klopfdog::bridge
