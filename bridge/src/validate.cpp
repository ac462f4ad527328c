#include "klopfdog/bridge/validate.hpp"

#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

#include "klopfdog/core/brain_config.hpp"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::bridge {

namespace {

bool finite_all(const double* values, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

bool in_unit_range(double value) noexcept { return value >= 0.0 && value <= 1.0; }
bool is_boolean(std::int8_t value) noexcept { return value == 0 || value == 1; }
bool valid_action(std::int8_t action) noexcept { return action >= 0 && action < actions::kActionCount; }

bool names_action(std::int8_t action, const std::string& name) noexcept {
  return valid_action(action) && name == actions::action_name(static_cast<actions::Action>(action));
}

bool is_touch_sensor(const std::string& name) noexcept {
  hal::TouchSensor sensor;
  return hal::parse_touch_sensor(name, &sensor);
}

const char* validate_sample(const lcmt_sensor_sample& sample) noexcept {
  if (!finite_all(sample.joint_angles, 18) || !finite_all(sample.accelerometer, 3))
    return "non-finite joint angle or acceleration";
  for (const auto contact : sample.paw_contact) {
    if (!is_boolean(contact)) return "paw contact is not a boolean";
  }
  for (const int touch :
       {sample.head_touch, sample.back_front_touch, sample.back_middle_touch, sample.back_rear_touch}) {
    if (touch < 0 || touch > 4095) return "touch raw value out of range 0..4095";
  }
  if (!is_boolean(sample.chin)) return "chin is not a boolean";
  for (const double distance : {sample.chest_distance, sample.head_near_distance, sample.head_far_distance}) {
    if (!std::isfinite(distance) || distance < 0.0 || distance > 10.0) return "IR distance not in 0..10 m";
  }
  return nullptr;
}

}  // namespace

const char* validate(const lcmt_sensor_frame& m) noexcept {
  if (m.schema_version != lcmt_sensor_frame::SCHEMA_VERSION) return "unknown schema_version";
  if (m.utime < 0 || m.frame_number < 0) return "negative utime or frame_number";
  if (m.sample_count < 1 || m.sample_count > 4) return "sample_count not in 1..4";
  for (int i = 0; i < m.sample_count; ++i) {
    if (const char* problem = validate_sample(m.samples[i])) return problem;
  }
  if (!is_boolean(m.ball_seen) || !is_boolean(m.action_finished))
    return "ball_seen or action_finished is not a boolean";
  if (!in_unit_range(m.ball_x) || !in_unit_range(m.ball_y) || !in_unit_range(m.ball_area))
    return "ball position or area not in 0..1";
  if (m.posture < 0 || m.posture > lcmt_sensor_frame::POSTURE_MOVING) return "unknown posture";
  if (!valid_action(m.action)) return "unknown action";
  for (int i = 0; i < hal::kStimulusCount; ++i) {
    if (!in_unit_range(m.stimuli[i])) return "stimulus not in 0..1 (or NaN)";
    if (m.stimulus_names[i] != hal::kStimulusNames[static_cast<std::size_t>(i)])
      return "stimulus names not in the documented order";
  }
  return nullptr;
}

const char* validate(const lcmt_action_command& m) noexcept {
  if (m.schema_version != lcmt_action_command::SCHEMA_VERSION) return "unknown schema_version";
  if (m.step < 0 || m.frame_number < 0) return "negative step or frame_number";
  if (!names_action(m.action, m.action_name)) return "unknown action, or action_name does not match action";
  return nullptr;
}

const char* validate(const lcmt_action_event& m) noexcept {
  if (m.schema_version != lcmt_action_event::SCHEMA_VERSION) return "unknown schema_version";
  if (m.kind < lcmt_action_event::KIND_STARTED || m.kind > lcmt_action_event::KIND_REFUSED)
    return "unknown event kind";
  if (!names_action(m.action, m.action_name)) return "unknown action, or action_name does not match action";
  if (m.reason < 0 || m.reason >= actions::kBlockCount ||
      m.reason_name != actions::block_name(static_cast<actions::Block>(m.reason))) {
    return "unknown reason, or reason_name does not match reason";
  }
  return nullptr;
}

const char* validate(const lcmt_stimulus_event& m) noexcept {
  if (m.schema_version != lcmt_stimulus_event::SCHEMA_VERSION) return "unknown schema_version";
  if (m.step < 0) return "negative step";
  if (m.input.empty() || m.input.size() > kNameCapacity) return "input name empty or too long";
  if (m.kind < lcmt_stimulus_event::KIND_ONSET || m.kind > lcmt_stimulus_event::KIND_CHANGE)
    return "unknown kind";
  if (!in_unit_range(m.value) || !in_unit_range(m.previous_value)) return "value not in 0..1";
  return nullptr;
}

const char* validate(const lcmt_trainer_command& m) noexcept {
  if (m.schema_version != lcmt_trainer_command::SCHEMA_VERSION) return "unknown schema_version";
  if (m.kind < lcmt_trainer_command::KIND_PRESS || m.kind > lcmt_trainer_command::KIND_HIDE_BALL)
    return "unknown kind";
  const bool touch =
      m.kind == lcmt_trainer_command::KIND_PRESS || m.kind == lcmt_trainer_command::KIND_RELEASE;
  if (touch && !is_touch_sensor(m.sensor)) return "press/release names no touch sensor";
  if (!touch && !m.sensor.empty()) return "sensor given for a command that is not press/release";
  if (!finite_all(m.ball_position, 3)) return "non-finite ball position";
  if (m.note.size() > kTextCapacity) return "note too long";
  return nullptr;
}

const char* validate_study_mark(const lcmt_trainer_command& m) noexcept {
  if (m.schema_version != lcmt_trainer_command::SCHEMA_VERSION) return "unknown schema_version";
  if (m.note.empty()) return "a study mark without a note";
  if (m.note.size() > kTextCapacity) return "note too long";
  return nullptr;
}

const char* validate(const lcmt_heartbeat& m) noexcept {
  if (m.schema_version != lcmt_heartbeat::SCHEMA_VERSION) return "unknown schema_version";
  if (m.process.empty() || m.process.size() > kNameCapacity) return "process name empty or too long";
  if (m.state < lcmt_heartbeat::STATE_STARTING || m.state > lcmt_heartbeat::STATE_SHUTTING_DOWN)
    return "unknown state";
  if (m.watchdog < lcmt_heartbeat::WATCHDOG_NONE || m.watchdog > lcmt_heartbeat::WATCHDOG_TRIPPED)
    return "unknown watchdog state";
  if (m.last_frame_number < -1 || m.messages_received < 0 || m.dropped_malformed < 0 ||
      m.dropped_invalid < 0 || m.publish_failures < 0) {
    return "negative counter";
  }
  if (m.text.size() > kTextCapacity) return "text too long";
  return nullptr;
}

const char* validate(const lcmt_brain_state& m) noexcept {
  if (m.schema_version != lcmt_brain_state::SCHEMA_VERSION) return "unknown schema_version";
  if (m.num_inputs < 1 || m.num_inputs > core::kMaxInputs) return "num_inputs not in 1..32";
  if (m.num_neurons < 1 || m.num_neurons > core::kMaxNeurons) return "num_neurons not in 1..16";
  if (m.model != "klopf1988" && m.model != "paper") return "unknown model";
  if (!finite_all(m.inputs.data(), m.inputs.size()) || !finite_all(m.activity.data(), m.activity.size())) {
    return "non-finite input or activity";
  }
  for (int n = 0; n < m.num_neurons; ++n) {
    const auto row = static_cast<std::size_t>(n);
    if (!finite_all(m.net_weight[row].data(), m.net_weight[row].size()) ||
        !finite_all(m.excitatory[row].data(), m.excitatory[row].size()) ||
        !finite_all(m.inhibitory[row].data(), m.inhibitory[row].size())) {
      return "non-finite weight";
    }
  }
  if (m.selected < -1 || m.selected >= m.num_neurons) return "selected out of range";
  const bool names_selected = m.selected < 0
                                  ? m.selected_action == "none"
                                  : m.selected_action == m.action_names[static_cast<std::size_t>(m.selected)];
  if (!names_selected) return "selected_action does not match selected";
  return nullptr;
}

namespace {

bool is_plain_name(const std::string& name) noexcept {
  if (name.size() > kNameCapacity) return false;
  for (const char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// The one behaviour a finding-US trial installs, or "" for training.
const char* check_phase_action(std::int8_t phase, const std::string& action) noexcept {
  if (phase == lcmt_brain_select::PHASE_TRAINING)
    return action.empty() ? nullptr : "an action given for training";
  if (phase != lcmt_brain_select::PHASE_FINDING_US) return "unknown phase";
  actions::Action parsed = actions::kNone;
  if (!actions::parse_action(action.c_str(), &parsed) || parsed == actions::kNone)
    return "finding US needs an action";
  return nullptr;
}

}  // namespace

const char* validate(const lcmt_brain_select& m) noexcept {
  if (m.schema_version != lcmt_brain_select::SCHEMA_VERSION) return "unknown schema_version";
  if (m.utime < 0 || m.request < 0) return "negative utime or request";
  if (m.set.empty() || !is_plain_name(m.set)) return "set name empty, too long or not plain";
  if (!is_plain_name(m.action)) return "action name too long or not plain";
  return check_phase_action(m.phase, m.action);
}

const char* validate(const lcmt_brain_installed& m) noexcept {
  if (m.schema_version != lcmt_brain_installed::SCHEMA_VERSION) return "unknown schema_version";
  if (m.utime < 0 || m.request < -1 || m.after_frame_number < -1) return "negative utime, request or frame";
  if (m.set.empty() || !is_plain_name(m.set) || !is_plain_name(m.action))
    return "set or action name not plain";
  if (m.accepted && !m.reason.empty()) return "a reason given for an accepted install";
  if (m.reason.size() > kTextCapacity || m.config.size() > kTextCapacity || m.us.size() > kTextCapacity) {
    return "reason, config or us too long";
  }
  return m.accepted ? check_phase_action(m.phase, m.action) : nullptr;
}

const char* validate(const lcmt_sensor_sample& m) noexcept { return validate_sample(m); }

const char* validate(const lcmt_link_health& m) noexcept {
  if (m.schema_version != lcmt_link_health::SCHEMA_VERSION) return "unknown schema_version";
  if (m.utime < 0) return "negative utime";
  if (m.robot.empty() || m.robot.size() > kTextCapacity) return "robot empty or too long";
  if (m.state < lcmt_link_health::STATE_CONNECTING || m.state > lcmt_link_health::STATE_DOWN)
    return "unknown state";
  for (const double ms : {m.round_trip_ms, m.round_trip_mean_ms}) {
    if (!std::isfinite(ms) || (ms < 0.0 && ms != -1.0)) return "round trip neither -1 nor >= 0 ms";
  }
  for (const auto count : {m.frames_received, m.frames_lost, m.sensor_frames, m.camera_images, m.connects,
                           m.reconnects, m.rejected, m.robot_rejected}) {
    if (count < 0) return "negative counter";
  }
  if (!std::isfinite(m.receive_bytes_per_s) || m.receive_bytes_per_s < 0.0)
    return "negative or non-finite rate";
  if (m.battery_percent < -1 || m.battery_percent > 100) return "battery_percent not in -1..100";
  if (!std::isfinite(m.temperature_c)) return "non-finite temperature";
  for (const auto flag : {m.battery_low, m.over_temperature, m.paused, m.fallen}) {
    if (!is_boolean(flag)) return "a flag is not a boolean";
  }
  if (m.text.size() > kTextCapacity) return "text too long";
  return nullptr;
}

namespace {

using Fields = std::initializer_list<std::string*>;

// A message of today's schema with every field at its default and its strings sized
// (names for kNameCapacity, texts for kTextCapacity), so that decoding into it does not
// allocate; the message's own defaults come after.
template <typename Message>
void start_fresh(Message& m, Fields names = {}, Fields texts = {}) {
  m = Message{};
  m.schema_version = Message::SCHEMA_VERSION;
  for (auto* name : names) name->reserve(kNameCapacity);
  for (auto* text : texts) text->reserve(kTextCapacity);
}

}  // namespace

void prepare(lcmt_sensor_frame& m) {
  start_fresh(m);
  m.sample_count = 1;
  for (int i = 0; i < hal::kStimulusCount; ++i) {
    m.stimulus_names[i].reserve(kNameCapacity);
    m.stimulus_names[i] = hal::kStimulusNames[static_cast<std::size_t>(i)];
  }
}

void prepare(lcmt_action_command& m) {
  start_fresh(m, {&m.action_name});
  m.action_name = "none";
}

void prepare(lcmt_action_event& m) {
  start_fresh(m, {&m.action_name, &m.reason_name});
  m.action_name = "none";
  m.reason_name = actions::block_name(actions::kNotBlocked);
}

void prepare(lcmt_stimulus_event& m) { start_fresh(m, {&m.input}); }

void prepare(lcmt_trainer_command& m) { start_fresh(m, {&m.sensor}, {&m.note}); }

void prepare(lcmt_heartbeat& m) {
  start_fresh(m, {&m.process}, {&m.text});
  m.last_frame_number = -1;
}

void prepare(lcmt_brain_state& m) {
  start_fresh(m, {&m.model, &m.selected_action});
  // The first message of a shape sizes the arrays; later ones of the same shape
  // (a brain's shape never changes) decode without allocating.
  m.input_names.reserve(core::kMaxInputs);
  m.inputs.reserve(core::kMaxInputs);
  m.action_names.reserve(core::kMaxNeurons);
  m.activity.reserve(core::kMaxNeurons);
  m.net_weight.reserve(core::kMaxNeurons);
  m.excitatory.reserve(core::kMaxNeurons);
  m.inhibitory.reserve(core::kMaxNeurons);
}

void prepare(lcmt_brain_select& m) { start_fresh(m, {&m.set, &m.action}); }

void prepare(lcmt_brain_installed& m) {
  start_fresh(m, {&m.set, &m.action}, {&m.reason, &m.config, &m.us});
  m.request = -1;
  m.after_frame_number = -1;
}

void prepare(lcmt_sensor_sample& m) { m = lcmt_sensor_sample{}; }

const char* validate(const lcmt_camera_image& m) noexcept {
  if (m.schema_version != lcmt_camera_image::SCHEMA_VERSION) return "unknown schema_version";
  if (m.utime < 0) return "negative utime";
  if (m.width < 1 || m.width > 640 || m.height < 1 || m.height > 480) return "size not within 640 x 480";
  if (m.format != "jpeg") return "format is not jpeg";
  if (m.size < 4 || m.size > kCameraImageMaxBytes) return "size not in 4..60000 bytes";
  // A JPEG file starts with its SOI marker, FF D8.
  if (static_cast<std::uint8_t>(m.data[0]) != 0xFF || static_cast<std::uint8_t>(m.data[1]) != 0xD8)
    return "data is not a JPEG";
  return nullptr;
}

void prepare(lcmt_camera_image& m) {
  start_fresh(m, {&m.format});
  m.data.reserve(kCameraImageMaxBytes);
}

void prepare(lcmt_link_health& m) {
  start_fresh(m, {}, {&m.robot, &m.text});
  m.round_trip_ms = -1.0;
  m.round_trip_mean_ms = -1.0;
  m.battery_percent = -1;
  m.temperature_c = -1.0;
}

}  // namespace klopfdog::bridge
