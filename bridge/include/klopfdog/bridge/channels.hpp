// Every LCM channel name klopfdog uses, in one place (docs/channels.md). With
// `--dog NAME` every channel is prefixed by "NAME/", so several dogs can share a
// network without hearing each other.
#pragma once

#include <string>
#include <string_view>

namespace klopfdog::bridge {

inline constexpr std::string_view kSensorFrameChannel = "SENSOR_FRAME";  // body -> brain, lcmt_sensor_frame
inline constexpr std::string_view kActionCommandChannel =
    "ACTION_COMMAND";                                                    // brain -> body, lcmt_action_command
inline constexpr std::string_view kActionEventChannel = "ACTION_EVENT";  // body, lcmt_action_event
inline constexpr std::string_view kStimulusEventChannel = "STIMULUS_EVENT";  // brain, lcmt_stimulus_event
inline constexpr std::string_view kBrainStateChannel = "BRAIN_STATE";        // brain, lcmt_brain_state
inline constexpr std::string_view kTrainerCommandChannel =
    "TRAINER_COMMAND";  // trainer -> body, lcmt_trainer_command
inline constexpr std::string_view kBrainHeartbeatChannel =
    "BRAIN_HEARTBEAT";  // brain -> body, lcmt_heartbeat (the ack)
inline constexpr std::string_view kBodyHeartbeatChannel = "BODY_HEARTBEAT";  // body, lcmt_heartbeat
inline constexpr std::string_view kLinkHealthChannel =
    "LINK_HEALTH";  // body (ers7 backend), lcmt_link_health
inline constexpr std::string_view kBrainSelectChannel =
    "BRAIN_SELECT";  // console -> study brain, lcmt_brain_select
inline constexpr std::string_view kBrainInstalledChannel =
    "BRAIN_INSTALLED";  // study brain, lcmt_brain_installed
inline constexpr std::string_view kStudyTrialChannel =
    "STUDY_TRIAL";  // experimenter's marks, lcmt_trainer_command
inline constexpr std::string_view kCameraImageChannel =
    "CAMERA_IMAGE";  // body or web session, lcmt_camera_image (for watchers only)

// A dog name: 1..32 of [A-Za-z0-9_-]. Empty means "no prefix".
bool valid_dog_name(std::string_view dog);

// The full channel names for one dog, built once so that publishing never
// builds a string.
struct Channels {
  explicit Channels(std::string_view dog = {});  // throws std::invalid_argument on a bad name

  std::string sensor_frame{kSensorFrameChannel};
  std::string action_command{kActionCommandChannel};
  std::string action_event{kActionEventChannel};
  std::string stimulus_event{kStimulusEventChannel};
  std::string brain_state{kBrainStateChannel};
  std::string trainer_command{kTrainerCommandChannel};
  std::string brain_heartbeat{kBrainHeartbeatChannel};
  std::string body_heartbeat{kBodyHeartbeatChannel};
  std::string link_health{kLinkHealthChannel};
  std::string brain_select{kBrainSelectChannel};
  std::string brain_installed{kBrainInstalledChannel};
  std::string study_trial{kStudyTrialChannel};
  std::string camera_image{kCameraImageChannel};
};

}  // namespace klopfdog::bridge
