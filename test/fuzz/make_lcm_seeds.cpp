// Writes the seed corpus of fuzz_lcm_messages: one good message of each type, with
// the type byte in front (fuzz_lcm_messages.cpp). Run by hand when a type changes:
//   clang++ -std=c++20 -Ibridge/include -Icore/include -Irobot/include \
//     -Ibuild/default/bridge/lcmtypes/cpp test/fuzz/make_lcm_seeds.cpp bridge/src/validate.cpp \
//     robot/actions/actions.cpp robot/motion/motion.cpp -llcm -o /tmp/make_lcm_seeds
//   /tmp/make_lcm_seeds test/fuzz/seeds/fuzz_lcm_messages
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "klopfdog/bridge/inbox.hpp"

namespace {

using namespace klopfdog;

template <class Message>
bool write_seed(const std::string& dir, int type, const Message& message) {
  const char* problem = nullptr;
  std::vector<std::uint8_t> bytes(1 + static_cast<std::size_t>(message.getEncodedSize()));
  bytes[0] = static_cast<std::uint8_t>(type);
  message.encode(bytes.data() + 1, 0, static_cast<int>(bytes.size() - 1));
  Message back;
  bridge::prepare(back);
  if (bridge::decode_checked(bytes.data() + 1, bytes.size() - 1, back, problem) !=
      bridge::Verdict::kAccepted) {
    std::fprintf(stderr, "%s: the seed is refused: %s\n", Message::getTypeName(), problem);
    return false;
  }
  const std::string path = dir + "/" + Message::getTypeName();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  return std::fclose(file) == 0 && ok;
}

template <class Message>
Message prepared() {
  Message message;
  bridge::prepare(message);
  return message;
}

lcmt_sensor_sample sample() {
  auto m = prepared<lcmt_sensor_sample>();
  m.accelerometer[2] = 9.81;
  m.head_touch = 12;
  m.chest_distance = 0.9;
  m.head_near_distance = 0.5;
  m.head_far_distance = 1.5;
  return m;
}

lcmt_brain_state brain_state() {
  auto m = prepared<lcmt_brain_state>();
  m.model = "klopf1988";
  m.num_inputs = 2;
  m.input_names = {"back_front", "chin"};
  m.inputs = {1.0, 0.0};
  m.num_neurons = 1;
  m.action_names = {"sit"};
  m.activity = {0.25};
  m.net_weight = {{0.3, 1.0}};
  m.excitatory = {{0.5, 1.0}};
  m.inhibitory = {{-0.2, 0.0}};
  m.selected = 0;
  m.selected_action = "sit";
  return m;
}

bool write_all(const std::string& dir) {
  auto frame = prepared<lcmt_sensor_frame>();
  frame.sample_count = 2;
  frame.samples[0] = frame.samples[1] = sample();
  auto command = prepared<lcmt_action_command>();
  command.action = lcmt_action_command::ACTION_SIT;
  command.action_name = "sit";
  auto event = prepared<lcmt_action_event>();
  auto stimulus = prepared<lcmt_stimulus_event>();
  stimulus.input = "chin";
  stimulus.value = 1.0;
  auto trainer = prepared<lcmt_trainer_command>();
  trainer.sensor = "head";
  trainer.note = "press the head";
  auto heartbeat = prepared<lcmt_heartbeat>();
  heartbeat.process = "brain";
  auto link = prepared<lcmt_link_health>();
  link.robot = "192.168.1.20:54321";
  link.state = lcmt_link_health::STATE_UP;
  auto select = prepared<lcmt_brain_select>();
  select.set = "natural";
  select.phase = lcmt_brain_select::PHASE_FINDING_US;
  select.action = "sit";
  auto installed = prepared<lcmt_brain_installed>();
  installed.accepted = 1;
  installed.set = "natural";
  installed.config = "natural-training.yaml";
  installed.us = "ball+chin+chest";
  auto camera = prepared<lcmt_camera_image>();
  camera.width = 208;
  camera.height = 160;
  camera.format = "jpeg";
  camera.data = {0xFF, 0xD8, 0xFF, 0xD9};  // a JPEG's start and end markers
  camera.size = static_cast<std::int32_t>(camera.data.size());
  // The type bytes follow kTypes in fuzz_lcm_messages.cpp; bit 7 rewrites the fingerprint.
  return write_seed(dir, 0x80, sample()) && write_seed(dir, 1, frame) && write_seed(dir, 2, command) &&
         write_seed(dir, 3, event) && write_seed(dir, 4, stimulus) && write_seed(dir, 5, brain_state()) &&
         write_seed(dir, 6, trainer) && write_seed(dir, 7, heartbeat) && write_seed(dir, 8, link) &&
         write_seed(dir, 9, select) && write_seed(dir, 10, installed) && write_seed(dir, 11, camera);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_lcm_seeds DIR\n");
    return 2;
  }
  return write_all(argv[1]) ? 0 : 1;
}
