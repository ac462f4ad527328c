#include "klopfdog/bridge/convert.hpp"

#include <algorithm>

#include "klopfdog/robot/touch_fields.hpp"

namespace klopfdog::bridge {

namespace {

void to_sample(const hal::SensorSample& in, lcmt_sensor_sample& out) noexcept {
  std::copy(in.joint_angles_rad.begin(), in.joint_angles_rad.end(), out.joint_angles);
  std::copy(in.accelerometer_mps2.begin(), in.accelerometer_mps2.end(), out.accelerometer);
  for (int leg = 0; leg < ers7::kLegCount; ++leg)
    out.paw_contact[leg] = in.paw_contact[static_cast<std::size_t>(leg)] ? 1 : 0;
  hal::copy_touch_sensors(in, out);
  out.chest_distance = in.chest_distance_m;
  out.head_near_distance = in.head_near_distance_m;
  out.head_far_distance = in.head_far_distance_m;
}

void from_sample(const lcmt_sensor_sample& in, hal::SensorSample& out) noexcept {
  std::copy(in.joint_angles, in.joint_angles + ers7::kJointCount, out.joint_angles_rad.begin());
  std::copy(in.accelerometer, in.accelerometer + 3, out.accelerometer_mps2.begin());
  for (int leg = 0; leg < ers7::kLegCount; ++leg)
    out.paw_contact[static_cast<std::size_t>(leg)] = in.paw_contact[leg] != 0;
  hal::copy_touch_sensors(in, out);
  out.chest_distance_m = in.chest_distance;
  out.head_near_distance_m = in.head_near_distance;
  out.head_far_distance_m = in.head_far_distance;
}

}  // namespace

void to_message(const hal::SensorUpdate& frame, const hal::Stimuli& stimuli,
                lcmt_sensor_frame& message) noexcept {
  message.utime = frame.utime;
  message.schema_version = lcmt_sensor_frame::SCHEMA_VERSION;
  message.frame_number = frame.frame_number;
  message.sample_count = static_cast<std::int8_t>(std::clamp(frame.sample_count, 1, hal::kSamplesPerUpdate));
  for (int i = 0; i < hal::kSamplesPerUpdate; ++i)
    to_sample(frame.samples[static_cast<std::size_t>(i)], message.samples[i]);
  message.ball_seen = frame.ball.seen ? 1 : 0;
  message.ball_x = frame.ball.x;
  message.ball_y = frame.ball.y;
  message.ball_area = frame.ball.area;
  message.posture = static_cast<std::int8_t>(frame.posture);
  message.action = static_cast<std::int8_t>(frame.action);
  message.action_finished = frame.action_finished ? 1 : 0;
  std::copy(stimuli.begin(), stimuli.end(), message.stimuli);
}

void from_message(const lcmt_sensor_frame& message, hal::SensorUpdate& frame,
                  hal::Stimuli& stimuli) noexcept {
  frame.utime = message.utime;
  frame.frame_number = message.frame_number;
  frame.sample_count = message.sample_count;
  for (int i = 0; i < hal::kSamplesPerUpdate; ++i)
    from_sample(message.samples[i], frame.samples[static_cast<std::size_t>(i)]);
  frame.ball = {message.ball_seen != 0, message.ball_x, message.ball_y, message.ball_area};
  frame.posture = static_cast<hal::Posture>(message.posture);
  frame.action = static_cast<actions::Action>(message.action);
  frame.action_finished = message.action_finished != 0;
  std::copy(message.stimuli, message.stimuli + hal::kStimulusCount, stimuli.begin());
}

void to_message(const actions::ActionEvent& event, std::int64_t utime, lcmt_action_event& message) noexcept {
  message.utime = utime;
  message.schema_version = lcmt_action_event::SCHEMA_VERSION;
  message.kind = static_cast<std::int8_t>(event.kind);
  message.action = static_cast<std::int8_t>(event.action);
  message.action_name = actions::action_name(event.action);
  message.reason = static_cast<std::int8_t>(event.reason);
  message.reason_name = actions::block_name(event.reason);
  message.frame = event.frame;
}

actions::Action action_of(const lcmt_action_command& message) noexcept {
  return static_cast<actions::Action>(message.action);
}

}  // namespace klopfdog::bridge
