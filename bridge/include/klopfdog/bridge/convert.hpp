// Between the HAL's structs and the LCM messages: what the body process needs to
// publish a sensor frame and to carry out the brain's commands.
#pragma once

#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/hal.hpp"
#include "klopfdog/robot/stimuli.hpp"

namespace klopfdog::bridge {

// Fills `message` (prepared once with prepare()) from a frame and its derived stimuli. No allocation.
void to_message(const hal::SensorUpdate& frame, const hal::Stimuli& stimuli,
                lcmt_sensor_frame& message) noexcept;
// The inverse, for a validated message.
void from_message(const lcmt_sensor_frame& message, hal::SensorUpdate& frame, hal::Stimuli& stimuli) noexcept;

// An action event as the body reports it; `utime` is the body's clock. No allocation
// once `message` is prepared.
void to_message(const actions::ActionEvent& event, std::int64_t utime, lcmt_action_event& message) noexcept;

// The command a validated action command asks for.
actions::Action action_of(const lcmt_action_command& message) noexcept;

}  // namespace klopfdog::bridge
