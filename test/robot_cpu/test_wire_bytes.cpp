// The wire's bytes on every CPU (docs/protocol.md): each frame type, encoded from fixed
// values and sealed with a fixed key, is compared with a fixed byte string. The PC and the
// robot share this codec, so the x86 build, the 32-bit build and the robot's MIPS build
// under qemu are held to one encoding, field by field, MAC and CRC included. Every frame is
// also written at, copied to and parsed from each misalignment: a MIPS CPU traps (SIGBUS)
// on a word access through a misaligned pointer, so a codec that ever read or wrote a
// multi-byte field through a wider pointer would kill this test there, as it would kill
// the object on the dog.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "wire.hpp"

using namespace klopfdog;
using namespace klopfdog::protocol;

namespace {

std::string hex(const std::uint8_t* bytes, int size) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (int i = 0; i < size; ++i) out += {digits[bytes[i] >> 4], digits[bytes[i] & 15]};
  return out;
}

const std::uint8_t kSessionKey[kKeyBytes] = {0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0a,
                                             0x0b, 0x0c, 0x0d, 0x0e, 0x0f, 0x10, 0x11, 0x12, 0x13, 0x14, 0x15,
                                             0x16, 0x17, 0x18, 0x19, 0x1a, 0x1b, 0x1c, 0x1d, 0x1e, 0x1f};
const std::uint32_t kSequence = 0x0a0b0c0d;

// A frame of `type` whose payload `encode` writes, sealed at each misalignment 0..3: the
// four must agree byte for byte, and each must parse where it lies.
template <typename Encode>
std::string sealed(int type, Direction direction, bool keyed, Encode encode) {
  alignas(8) std::uint8_t buffers[4][kMaxFrameBytes + 8];
  std::string first;
  for (int offset = 0; offset < 4; ++offset) {
    std::uint8_t* out = buffers[offset] + offset;
    const int payload = encode(out + kHeaderBytes);
    const int size =
        seal_frame(out, type, payload, kSequence, direction, keyed ? kSessionKey : nullptr, BuiltinMac());
    FrameView view{};
    EXPECT_EQ(parse_frame(out, size, &view), kParsed) << "type " << type << " at offset " << offset;
    EXPECT_EQ(view.sequence, kSequence);
    if (keyed) {
      EXPECT_TRUE(mac_valid(view, direction, kSessionKey, BuiltinMac()));
    }
    const std::string bytes = hex(out, size);
    if (offset == 0) first = bytes;
    EXPECT_EQ(bytes, first) << "type " << type << " sealed at offset " << offset;
  }
  return first;
}

// A copy of `frame` at each misalignment, parsed there, for a decoder to read.
template <typename Decode>
void decode_everywhere(const std::string& frame_hex, Decode decode) {
  const int size = static_cast<int>(frame_hex.size() / 2);
  for (int offset = 1; offset < 4; ++offset) {
    alignas(8) std::uint8_t buffer[kMaxFrameBytes + 8];
    for (int i = 0; i < size; ++i)
      buffer[offset + i] = static_cast<std::uint8_t>(std::stoi(frame_hex.substr(2 * i, 2), nullptr, 16));
    FrameView view{};
    ASSERT_EQ(parse_frame(buffer + offset, size, &view), kParsed) << "at offset " << offset;
    decode(view);
  }
}

openr::LinkSensorFrame sensor_frame() {
  openr::LinkSensorFrame frame{};
  frame.frame_number = 0x11223344;
  frame.sample_count = ers7::kFramesPerUpdate;
  for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
    openr::LinkSample& s = frame.samples[k];
    for (int j = 0; j < ers7::kJointCount; ++j) s.joint_urad[j] = -1000000 * (j + 1) + k;
    s.accel_um_s2[0] = -123456;
    s.accel_um_s2[1] = 654321;
    s.accel_um_s2[2] = 9810000 + k;
    s.head_touch = 0x0102;
    s.back_front_touch = 0x0304;
    s.back_middle_touch = 0x0506;
    s.back_rear_touch = 0x0708;
    s.chin = k & 1;
    for (int leg = 0; leg < ers7::kLegCount; ++leg) s.paw[leg] = (leg + k) & 1;
    s.chest_um = 190000;
    s.head_near_um = 55000 + k;
    s.head_far_um = 1500000;
  }
  frame.action = actions::kBackward;
  frame.action_finished = true;
  frame.key_pose = motion::kPoseSit;
  frame.walking = false;
  frame.settled = true;
  frame.state = openr::kRunning;
  return frame;
}

}  // namespace

TEST(WireBytes, HeaderFieldsAreLittleEndian) {
  alignas(4) std::uint8_t out[kMaxFrameBytes + 1];
  Heartbeat heartbeat{0x0102030405060708ULL};
  const int size = seal_frame(out + 1, kHeartbeat, encode_heartbeat(heartbeat, out + 1 + kHeaderBytes),
                              kSequence, kToRobot, kSessionKey, BuiltinMac());
  const std::uint8_t* f = out + 1;
  EXPECT_EQ(hex(f, 4), "4b440111") << "magic KD, version 1, type";
  EXPECT_EQ(hex(f + 4, 2), "0800") << "payload length 8, low byte first";
  EXPECT_EQ(hex(f + 8, 4), "0d0c0b0a") << "sequence, low byte first";
  EXPECT_EQ(hex(f + kHeaderBytes, 8), "0807060504030201") << "a 64-bit field, low byte first";
  EXPECT_EQ(size, kHeaderBytes + 8 + kTrailerBytes);
}

TEST(WireBytes, HandshakeFrames) {
  Hello hello{};
  for (int i = 0; i < kNonceBytes; ++i) hello.client_nonce[i] = static_cast<std::uint8_t>(0xa0 + i);
  hello.camera_fps = 15;
  hello.camera_scale = 2;
  const std::string hello_hex =
      sealed(kHello, kToRobot, false, [&](std::uint8_t* p) { return encode_hello(hello, p); });
  EXPECT_EQ(hello_hex,
            "4b440101140000000d0c0b0aa0a1a2a3a4a5a6a7a8a9aaabacadaeaf0f02000000000000000000000000000000000000"
            "e8698db1");
  decode_everywhere(hello_hex, [&](const FrameView& view) {
    Hello back{};
    ASSERT_TRUE(decode_hello(view, &back));
    EXPECT_EQ(std::memcmp(back.client_nonce, hello.client_nonce, kNonceBytes), 0);
    EXPECT_EQ(back.camera_fps, 15);
    EXPECT_EQ(back.camera_scale, 2);
  });

  Challenge challenge{};
  for (int i = 0; i < kNonceBytes; ++i) challenge.server_nonce[i] = static_cast<std::uint8_t>(0xb0 + i);
  for (int i = 0; i < kProofBytes; ++i) challenge.robot_proof[i] = static_cast<std::uint8_t>(i * 7);
  const std::string challenge_hex =
      sealed(kChallenge, kToPc, false, [&](std::uint8_t* p) { return encode_challenge(challenge, p); });
  EXPECT_EQ(challenge_hex,
            "4b440102300000000d0c0b0ab0b1b2b3b4b5b6b7b8b9babbbcbdbebf00070e151c232a31383f464d545b626970777e85"
            "8c939aa1a8afb6bdc4cbd2d900000000000000000000000000000000708e9488");
  decode_everywhere(challenge_hex, [&](const FrameView& view) {
    Challenge back{};
    ASSERT_TRUE(decode_challenge(view, &back));
    EXPECT_EQ(std::memcmp(&back, &challenge, sizeof back), 0);
  });

  Welcome welcome{15, 2, 104, 80, 480};
  const std::string welcome_hex =
      sealed(kWelcome, kToPc, true, [&](std::uint8_t* p) { return encode_welcome(welcome, p); });
  EXPECT_EQ(welcome_hex,
            "4b4401040a0000000d0c0b0a0f0268005000e00100007242993e09537af8ec386e0b85f81a621f9880f0");
  decode_everywhere(welcome_hex, [&](const FrameView& view) {
    Welcome back{};
    ASSERT_TRUE(decode_welcome(view, &back));
    EXPECT_EQ(back.camera_width, 104);
    EXPECT_EQ(back.watchdog_ms, 480);
  });
}

TEST(WireBytes, CommandsAndPongs) {
  Command command{{openr::kCommandAction, actions::kSit}, 0x01020304};
  const std::string command_hex =
      sealed(kCommand, kToRobot, true, [&](std::uint8_t* p) { return encode_command(command, p); });
  EXPECT_EQ(command_hex, "4b440110080000000d0c0b0a00030000040302013e6e6297c6c2f5a3dc181db335c7409013b5da3d");
  decode_everywhere(command_hex, [&](const FrameView& view) {
    Command back{};
    ASSERT_TRUE(decode_command(view, &back));
    EXPECT_EQ(back.command.kind, openr::kCommandAction);
    EXPECT_EQ(back.command.action, actions::kSit);
    EXPECT_EQ(back.answers_frame, 0x01020304u);
  });

  Pong pong{0x1122334455667788ULL, 0x01020304, 0x0a0b0c0d};
  const std::string pong_hex =
      sealed(kPong, kToPc, true, [&](std::uint8_t* p) { return encode_pong(pong, p); });
  EXPECT_EQ(
      pong_hex,
      "4b440123100000000d0c0b0a8877665544332211040302010d0c0b0ace8d8ce9d8bcd2a96b5c604a19ec9e0db6c6b3fa");
  decode_everywhere(pong_hex, [&](const FrameView& view) {
    Pong back{};
    ASSERT_TRUE(decode_pong(view, &back));
    EXPECT_EQ(back.pc_time_us, pong.pc_time_us);
    EXPECT_EQ(back.rejected, pong.rejected);
    EXPECT_EQ(back.roundtrip_us, pong.roundtrip_us);
  });
}

TEST(WireBytes, HealthAndEvents) {
  Health health{};
  health.report.frame_number = 0x01020304;
  health.report.state = openr::kHaltedForPower;
  health.report.motor_power = true;
  health.report.battery_low = true;
  health.report.battery_percent = 9;
  health.report.temperature_c = 61.25;
  health.report.command_underruns = 0x0a0b;
  health.rejected = 7;
  const std::string health_hex =
      sealed(kHealth, kToPc, true, [&](std::uint8_t* p) { return encode_health(health, p); });
  EXPECT_EQ(health_hex,
            "4b440121140000000d0c0b0a0403020107110900ed1700000b0a0000070000001191cd11aac714c8afcca987a715aaf6"
            "a73f0b93");
  decode_everywhere(health_hex, [&](const FrameView& view) {
    Health back{};
    ASSERT_TRUE(decode_health(view, &back));
    EXPECT_EQ(back.report.state, openr::kHaltedForPower);
    EXPECT_EQ(back.report.battery_percent, 9);
    EXPECT_DOUBLE_EQ(back.report.temperature_c, 61.25);
    EXPECT_EQ(back.report.command_underruns, 0x0a0b);
    EXPECT_EQ(back.rejected, 7u);
  });

  actions::ActionEvent event{actions::kRefused, actions::kForward, actions::kFallen, 0x01020304};
  const std::string event_hex =
      sealed(kEvent, kToPc, true, [&](std::uint8_t* p) { return encode_event(event, p); });
  EXPECT_EQ(event_hex, "4b440122080000000d0c0b0a0301020004030201d9a56d80a47343bf166624812c98beea25f52d6b");
  decode_everywhere(event_hex, [&](const FrameView& view) {
    actions::ActionEvent back{};
    ASSERT_TRUE(decode_event(view, &back));
    EXPECT_EQ(back.kind, actions::kRefused);
    EXPECT_EQ(back.reason, actions::kFallen);
    EXPECT_EQ(back.frame, 0x01020304);
  });
}

TEST(WireBytes, SensorFrame) {
  const openr::LinkSensorFrame frame = sensor_frame();
  const std::string sensor_hex =
      sealed(kSensor, kToPc, true, [&](std::uint8_t* p) { return encode_sensor(frame, p); });
  EXPECT_EQ(sensor_hex,
            "4b4401201c0200000d0c0b0a443322110402010200010300c0bdf0ff807be1ff4039d2ff00f7c2ffc0b4b3ff8072a4ff"
            "403095ff00ee85ffc0ab76ff806967ff402758ff00e548ffc0a239ff80602aff401e1bff00dc0bffc099fcfe8057edfe"
            "c01dfefff1fb090050b09500020100000403000006050000080700000000000000000000010000000000000001000000"
            "30e60200d8d6000060e31600c1bdf0ff817be1ff4139d2ff01f7c2ffc1b4b3ff8172a4ff413095ff01ee85ffc1ab76ff"
            "816967ff412758ff01e548ffc1a239ff81602aff411e1bff01dc0bffc199fcfe8157edfec01dfefff1fb090051b09500"
            "02010000040300000605000008070000010000000100000000000000010000000000000030e60200d9d6000060e31600"
            "c2bdf0ff827be1ff4239d2ff02f7c2ffc2b4b3ff8272a4ff423095ff02ee85ffc2ab76ff826967ff422758ff02e548ff"
            "c2a239ff82602aff421e1bff02dc0bffc299fcfe8257edfec01dfefff1fb090052b09500020100000403000006050000"
            "08070000000000000000000001000000000000000100000030e60200dad6000060e31600c3bdf0ff837be1ff4339d2ff"
            "03f7c2ffc3b4b3ff8372a4ff433095ff03ee85ffc3ab76ff836967ff432758ff03e548ffc3a239ff83602aff431e1bff"
            "03dc0bffc399fcfe8357edfec01dfefff1fb090053b09500020100000403000006050000080700000100000001000000"
            "00000000010000000000000030e60200dbd6000060e31600685d887a78c4049c6f928811c3d982f0cd92c22a");
  decode_everywhere(sensor_hex, [&](const FrameView& view) {
    openr::LinkSensorFrame back{};
    ASSERT_TRUE(decode_sensor(view, &back));
    EXPECT_EQ(back.frame_number, frame.frame_number);
    for (int k = 0; k < ers7::kFramesPerUpdate; ++k) {
      EXPECT_EQ(std::memcmp(back.samples[k].joint_urad, frame.samples[k].joint_urad,
                            sizeof frame.samples[k].joint_urad),
                0);
      EXPECT_EQ(back.samples[k].accel_um_s2[2], frame.samples[k].accel_um_s2[2]);
      EXPECT_EQ(back.samples[k].head_near_um, frame.samples[k].head_near_um);
    }
    EXPECT_EQ(back.action, actions::kBackward);
    EXPECT_EQ(back.state, openr::kRunning);
  });
}

TEST(WireBytes, CameraChunk) {
  std::uint8_t pixels[40];
  for (int i = 0; i < 40; ++i) pixels[i] = static_cast<std::uint8_t>(i * 5);
  CameraChunk chunk{0x01020304, 0x11223344, 52, 40, 0x0c0a, pixels, 40};
  const std::string chunk_hex =
      sealed(kCameraChunk, kToPc, true, [&](std::uint8_t* p) { return encode_camera_chunk(chunk, p); });
  EXPECT_EQ(chunk_hex,
            "4b440124380000000d0c0b0a0403020144332211340028000a0c000000050a0f14191e23282d32373c41464b50555a5f"
            "64696e73787d82878c91969ba0a5aaafb4b9bec381c1e4d585b539d2c252cbf180d24a518cf794a3");
  decode_everywhere(chunk_hex, [&](const FrameView& view) {
    CameraChunk back{};
    ASSERT_TRUE(decode_camera_chunk(view, &back));
    EXPECT_EQ(back.image_number, chunk.image_number);
    EXPECT_EQ(back.width, 52);
    EXPECT_EQ(back.offset, 0x0c0au);
    ASSERT_EQ(back.size, 40);
    EXPECT_EQ(std::memcmp(back.data, pixels, 40), 0);
  });
}
