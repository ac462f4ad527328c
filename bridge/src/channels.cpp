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

Channels::Channels(std::string_view dog) {
  if (!valid_dog_name(dog)) {
    throw std::invalid_argument("bad dog name '" + std::string(dog) + "': use 1 to 32 of A-Z a-z 0-9 _ -");
  }
  if (dog.empty()) return;
  std::string* const names[] = {&sensor_frame, &action_command,  &action_event,    &stimulus_event,
                                &brain_state,  &trainer_command, &brain_heartbeat, &body_heartbeat,
                                &link_health,  &brain_select,    &brain_installed, &study_trial,
                                &camera_image};
  // Every channel is in the list: a new one cannot be left without its prefix.
  static_assert(sizeof names / sizeof names[0] * sizeof(std::string) == sizeof(Channels));
  const std::string prefix = std::string(dog) + "/";
  for (std::string* name : names) name->insert(0, prefix);
}

}  // namespace klopfdog::bridge
