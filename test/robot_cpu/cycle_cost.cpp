// cycle_cost CYCLES CAMERA_FPS CAMERA_SCALE [frames]: the body object's own work for CYCLES
// sensor updates of 32 ms (or, with `frames`, CYCLES 8 ms joint frames alone), for counting its instructions
// on the dog's CPU (cycle_cost.sh runs it under qemu-mipsel and counts every instruction executed, for CYCLES
// and for 0: the difference is the cycles' cost). Each update does with klopfdog's own on-robot code what
// KlopfBody's NotifySensor and its command buffer do (robot/openr/KlopfBody.cc): read four
// 8 ms samples, watch for a fall, take the PC's command every third update (its frame
// parsed, its MAC checked, replay window), four 8 ms frames of joint targets from the
// action executor and the motion module, and the sensor frame encoded and sealed for the
// PC; health every 256 ms. With the camera on, each update's camera layer is copied
// (LinkMailbox), and images averaged down by the scale go out as sealed 1 KiB chunks at
// AntLink's pace. What OPEN-R itself does (the system's calls, Aperios's scheduling, the network
// stack) is the system's cost, not the object's, and is not here.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/motion.hpp"
#include "link.hpp"
#include "safety.hpp"
#include "wire.hpp"

using namespace klopfdog;
using namespace klopfdog::protocol;

namespace {

const std::uint8_t kKey[kKeyBytes] = {7};
std::uint8_t frame_buffer[kMaxFrameBytes];
volatile std::uint32_t sink;  // keeps the work from being optimised away

struct Camera {
  int fps, scale;
  std::vector<std::uint8_t> layer, image;
  long credit = 1000;  // as AntLink's session starts
  int bytes = 0, sent = 0;
  std::uint32_t images = 0;
};

openr::LinkSensorFrame read_samples(std::uint32_t update, const std::int32_t (&raw)[4][38]) {
  openr::LinkSensorFrame frame{};
  frame.frame_number = update * ers7::kFramesPerUpdate;
  frame.sample_count = ers7::kFramesPerUpdate;
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    openr::LinkSample& s = frame.samples[k];
    for (int j = 0; j < ers7::kJointCount; ++j) s.joint_urad[j] = raw[k][j];
    for (int a = 0; a < 3; ++a) s.accel_um_s2[a] = raw[k][18 + a];
    s.head_touch = raw[k][21];
    s.back_front_touch = raw[k][22];
    s.back_middle_touch = raw[k][23];
    s.back_rear_touch = raw[k][24];
    s.chin = raw[k][25];
    for (int leg = 0; leg < ers7::kLegCount; ++leg) s.paw[leg] = raw[k][26 + leg];
    s.chest_um = raw[k][30];
    s.head_near_um = raw[k][31];
    s.head_far_um = raw[k][32];
  }
  return frame;
}

// AntLink's pace: a new image once the last is sent and 1/fps has passed, and at most
// kChunksPerUpdate chunks in each update's send (its budget of about 1.8 Mbit/s).
const int kChunksPerUpdate = 7;

void send_camera(openr::LinkMailbox& mailbox, Camera& camera, std::uint32_t update) {
  const long credit = camera.credit + static_cast<long>(ers7::kSensorUpdateMs) * camera.fps;
  camera.credit = credit < 2000 ? credit : 2000;
  const int width = ers7::kCameraWidth, height = ers7::kCameraHeight - 1;
  openr::CameraLayer layer{update,
                           width,
                           height,
                           3 * width,
                           camera.layer.data(),
                           camera.layer.data() + width,
                           camera.layer.data() + 2 * width};
  mailbox.on_camera_layer(layer);  // the layer comes every 33 ms, sent or not
  if (camera.sent >= camera.bytes && camera.credit >= 1000) {
    camera.credit -= 1000;
    camera.bytes =
        openr::scale_camera_layer(mailbox.latest_camera_layer(), camera.scale, camera.image.data());
    camera.sent = 0;
    ++camera.images;
  }
  for (int chunks = 0; chunks < kChunksPerUpdate && camera.sent < camera.bytes; ++chunks) {
    const int size = camera.bytes - camera.sent < kCameraChunkDataBytes ? camera.bytes - camera.sent
                                                                        : kCameraChunkDataBytes;
    CameraChunk chunk{camera.images,
                      update,
                      width / camera.scale,
                      height / camera.scale,
                      static_cast<std::uint32_t>(camera.sent),
                      camera.image.data() + camera.sent,
                      size};
    const int payload = encode_camera_chunk(chunk, frame_buffer + kHeaderBytes);
    sink = static_cast<std::uint32_t>(
        seal_frame(frame_buffer, kCameraChunk, payload, update, kToPc, kKey, BuiltinMac()));
    camera.sent += size;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && !(argc == 5 && std::strcmp(argv[4], "frames") == 0)) {
    std::fprintf(stderr, "usage: cycle_cost CYCLES CAMERA_FPS CAMERA_SCALE [frames]\n");
    return 2;
  }
  const long cycles = std::atol(argv[1]);
  const bool frames_only = argc == 5;
  Camera camera{std::atoi(argv[2]), std::atoi(argv[3]), {}, {}};
  camera.layer.assign(static_cast<std::size_t>(3 * ers7::kCameraWidth * ers7::kCameraHeight), 128);
  camera.image.assign(camera.layer.size(), 0);
  static openr::LinkMailbox mailbox;
  motion::MotionGenerator motion(motion::kStand);
  actions::ActionExecutor executor(motion);
  openr::FallDetector fall;
  ReplayWindow replay;
  std::int32_t raw[4][38] = {};
  for (auto& sample : raw) sample[20] = 9810000;  // standing: the force points up

  // The PC's command, as it arrives every 96 ms: a sealed frame to parse and check.
  std::uint8_t command_frame[kMaxFrameBytes];
  const Command command{{openr::kCommandAction, actions::kForward}, 0};
  int command_size = 0;

  executor.command(actions::kForward);
  if (frames_only) {
    // One 8 ms frame of a walking dog: the targets and their conversion to micro-radians.
    for (long frame = 1; frame <= cycles; ++frame) {
      if (frame % 96 == 0) executor.command(actions::kForward);  // a walk bout lasts 1 s
      double targets[ers7::kJointCount];
      executor.next_frame(targets);
      for (int j = 0; j < ers7::kJointCount; ++j) raw[0][j] = static_cast<std::int32_t>(targets[j] * 1e6);
    }
    std::printf("frames %ld\n", cycles);
    return 0;
  }
  for (long update = 1; update <= cycles; ++update) {
    openr::LinkSensorFrame frame = read_samples(static_cast<std::uint32_t>(update), raw);
    for (const openr::LinkSample& s : frame.samples)
      fall.add_sample(s.accel_um_s2[0] / 1e6, s.accel_um_s2[1] / 1e6, s.accel_um_s2[2] / 1e6);
    if (update % 3 == 1) {
      command_size =
          seal_frame(command_frame, kCommand, encode_command(command, command_frame + kHeaderBytes),
                     static_cast<std::uint32_t>(update), kToRobot, kKey, BuiltinMac());
      FrameView view{};
      Command received{};
      if (parse_frame(command_frame, command_size, &view) == kParsed &&
          mac_valid(view, kToRobot, kKey, BuiltinMac()) && replay.accept(view.sequence) &&
          decode_command(view, &received))
        executor.command(received.command.action);
    }
    for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
      double targets[ers7::kJointCount];
      executor.next_frame(targets);
      for (int j = 0; j < ers7::kJointCount; ++j) raw[k][j] = static_cast<std::int32_t>(targets[j] * 1e6);
    }
    mailbox.on_sensor_frame(frame);
    openr::LinkSensorFrame out;
    mailbox.take_sensor_frame(&out);
    sink = static_cast<std::uint32_t>(
        seal_frame(frame_buffer, kSensor, encode_sensor(out, frame_buffer + kHeaderBytes),
                   static_cast<std::uint32_t>(update), kToPc, kKey, BuiltinMac()));
    if (update % 8 == 0) {
      Health health{};
      health.report.state = openr::kRunning;
      sink = static_cast<std::uint32_t>(
          seal_frame(frame_buffer, kHealth, encode_health(health, frame_buffer + kHeaderBytes),
                     static_cast<std::uint32_t>(update), kToPc, kKey, BuiltinMac()));
    }
    if (camera.fps > 0) send_camera(mailbox, camera, static_cast<std::uint32_t>(update));
  }
  std::printf("cycles %ld camera_fps %d scale %d images %u\n", cycles, camera.fps, camera.scale,
              camera.images);
  return 0;
}
