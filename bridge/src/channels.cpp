#include "klopfdog/bridge/channels.hpp"

#include <stdexcept>

namespace klopfdog::bridge {

bool valid_dog_name(std::string_view dog) {
  if (dog.size() > 32) return false;
  for (const char c : dog) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

namespace {

std::string channel_for(std::string_view dog, std::string_view base) {
  std::string name;
  if (!dog.empty()) name.append(dog).append("/");
  return name.append(base);
}

}  // namespace

Channels::Channels(std::string_view dog) {
  if (!valid_dog_name(dog)) {
    throw std::invalid_argument("bad dog name '" + std::string(dog) + "': use 1 to 32 of A-Z a-z 0-9 _ -");
  }
  sensor_frame = channel_for(dog, kSensorFrameChannel);
  action_command = channel_for(dog, kActionCommandChannel);
  action_event = channel_for(dog, kActionEventChannel);
  stimulus_event = channel_for(dog, kStimulusEventChannel);
  brain_state = channel_for(dog, kBrainStateChannel);
  trainer_command = channel_for(dog, kTrainerCommandChannel);
  brain_heartbeat = channel_for(dog, kBrainHeartbeatChannel);
  body_heartbeat = channel_for(dog, kBodyHeartbeatChannel);
  link_health = channel_for(dog, kLinkHealthChannel);
  brain_select = channel_for(dog, kBrainSelectChannel);
  brain_installed = channel_for(dog, kBrainInstalledChannel);
  study_trial = channel_for(dog, kStudyTrialChannel);
}

}  // namespace klopfdog::bridge
