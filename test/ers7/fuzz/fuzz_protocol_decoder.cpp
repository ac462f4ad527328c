// libFuzzer target for the robot's protocol decoder (docs/protocol.md#fuzzing): any
// bytes, as a TCP stream would bring them into the robot's receive buffer, and as a
// payload handed straight to every decoder (so that the fuzzer need not forge a CRC to
// reach them), and as a key file and a link config. Nothing may crash, read out of
// bounds or overflow; ASan and UBSan are on.
#include <stdint.h>
#include <string.h>

#include "link_config.hpp"
#include "wire.hpp"

using namespace klopfdog;
using namespace klopfdog::protocol;

namespace {

const BuiltinMac kMac;
const uint8_t kKey[kKeyBytes] = {7, 1, 8, 2, 8, 1, 8, 2, 8, 4, 5, 9, 0, 4, 5, 2,
                                 3, 5, 3, 6, 0, 2, 8, 7, 4, 7, 1, 3, 5, 2, 6, 6};

void decode_everything(const FrameView& view) {
  Hello hello;
  Challenge challenge;
  Response response;
  Welcome welcome;
  Command command;
  Heartbeat heartbeat;
  Pong pong;
  openr::LinkSensorFrame sensor;
  Health health;
  actions::ActionEvent event;
  CameraChunk chunk;
  decode_hello(view, &hello);
  decode_challenge(view, &challenge);
  decode_response(view, &response);
  decode_welcome(view, &welcome);
  decode_command(view, &command);
  decode_heartbeat(view, &heartbeat);
  decode_pong(view, &pong);
  decode_sensor(view, &sensor);
  decode_health(view, &health);
  decode_event(view, &event);
  if (decode_camera_chunk(view, &chunk)) {
    static uint8_t image[3 * ers7::kCameraWidth * ers7::kCameraHeight];
    memcpy(image + chunk.offset, chunk.data, static_cast<size_t>(chunk.size));  // as the PC reassembles it
  }
}

void as_stream(const uint8_t* data, int size) {
  ReplayWindow window;
  int at = 0;
  while (at < size) {
    FrameView view;
    const ParseResult result = parse_frame(data + at, size - at, &view);
    if (result == kNeedMore) break;
    if (result != kParsed) {
      at += resync_offset(data + at, size - at);
      continue;
    }
    mac_valid(view, kToRobot, kKey, kMac);
    mac_valid(view, kToPc, kKey, kMac);
    window.accept(view.sequence);
    decode_everything(view);
    at += view.frame_size;
  }
}

void as_payload(const uint8_t* data, int size) {
  if (size < 1) return;
  static const int kTypes[] = {kHello,  kChallenge, kResponse, kWelcome, kCommand,    kHeartbeat,
                               kSensor, kHealth,    kEvent,    kPong,    kCameraChunk};
  const int payload = size - 1 < kMaxPayloadBytes ? size - 1 : kMaxPayloadBytes;
  FrameView view;
  view.type = kTypes[data[0] % (sizeof kTypes / sizeof kTypes[0])];
  view.sequence = 1;
  view.payload = data + 1;
  view.payload_size = payload;
  view.frame = data;
  view.frame_size = size;
  decode_everything(view);
}

void as_text(const uint8_t* data, size_t size) {
  static char text[4096];
  const size_t n = size < sizeof text - 1 ? size : sizeof text - 1;
  memcpy(text, data, n);
  text[n] = '\0';
  uint8_t key[kMaxKeyBytes];
  parse_key_text(text, key);
  openr::LinkConfig config = openr::default_link_config();
  char error[96];
  openr::parse_link_config(text, &config, error, sizeof error);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const int bounded = size < 1 << 16 ? static_cast<int>(size) : 1 << 16;
  as_stream(data, bounded);
  as_payload(data, bounded);
  as_text(data, size);
  return 0;
}
