// The wire codec alone: every payload round-trips; every kind of bad frame is refused
// for its own reason; the replay window; the handshake between PcSession and the
// robot's computations; key and config text.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "crc32.hpp"
#include "link_config.hpp"
#include "wire.hpp"
#ifndef KLOPFDOG_ROBOT_SIDE_ONLY
#include "openssl_mac.hpp"
#include "pc_session.hpp"
#else  // test/m32 builds the robot's half alone, as a 32-bit program: no PC session, no OpenSSL
#include <array>
namespace klopfdog::ers7_link {
using Frame = std::array<std::uint8_t, protocol::kMaxFrameBytes>;
}
#endif

using namespace klopfdog;
using namespace klopfdog::protocol;

namespace {

const BuiltinMac kMac;
const std::uint8_t kKey[kKeyBytes] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15, 16,
                                      17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32};

struct Built {
  ers7_link::Frame bytes{};
  int size = 0;
};

Built command_frame(actions::Action action, std::uint32_t sequence, const std::uint8_t* key = kKey) {
  Built f;
  Command c{};
  c.command.kind = openr::kCommandAction;
  c.command.action = action;
  c.answers_frame = 42;
  f.size = seal_frame(f.bytes.data(), kCommand, encode_command(c, f.bytes.data() + kHeaderBytes), sequence,
                      kToRobot, key, kMac);
  return f;
}

void fix_crc(Built& f) {
  const std::uint32_t crc = crc32(f.bytes.data(), static_cast<std::size_t>(f.size - kCrcBytes));
  for (int i = 0; i < 4; ++i)
    f.bytes[static_cast<std::size_t>(f.size - kCrcBytes + i)] = static_cast<std::uint8_t>(crc >> (8 * i));
}

openr::LinkSensorFrame sample_sensor_frame() {
  openr::LinkSensorFrame f{};
  f.frame_number = 123456;
  f.sample_count = 4;
  for (int k = 0; k < 4; ++k) {
    for (int j = 0; j < ers7::kJointCount; ++j) f.samples[k].joint_urad[j] = -1500000 + 1000 * j + k;
    f.samples[k].accel_um_s2[2] = 9810000;
    f.samples[k].back_middle_touch = 40;
    f.samples[k].paw[2] = 1;
    f.samples[k].chest_um = 420000;
  }
  f.action = actions::kBackward;
  f.action_finished = false;
  f.key_pose = 2;
  f.walking = true;
  f.settled = false;
  f.state = openr::kRunning;
  return f;
}

}  // namespace

TEST(WireCodec, ACommandRoundTripsAndAuthenticates) {
  const Built f = command_frame(actions::kSit, 7);
  EXPECT_EQ(f.size, kHeaderBytes + 8 + kTrailerBytes);
  FrameView v{};
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  EXPECT_EQ(v.sequence, 7u);
  EXPECT_TRUE(mac_valid(v, kToRobot, kKey, kMac));
  EXPECT_FALSE(mac_valid(v, kToPc, kKey, kMac)) << "a frame must not be valid the other way round";
  Command c{};
  ASSERT_TRUE(decode_command(v, &c));
  EXPECT_EQ(c.command.action, actions::kSit);
  EXPECT_EQ(c.answers_frame, 42u);
}

TEST(WireCodec, SensorFrameHealthEventAndCameraChunkRoundTrip) {
  Built f;
  const openr::LinkSensorFrame sent = sample_sensor_frame();
  f.size = seal_frame(f.bytes.data(), kSensor, encode_sensor(sent, f.bytes.data() + kHeaderBytes), 1, kToPc,
                      kKey, kMac);
  FrameView v{};
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  openr::LinkSensorFrame got{};
  ASSERT_TRUE(decode_sensor(v, &got));
  EXPECT_EQ(got.frame_number, sent.frame_number);
  EXPECT_EQ(std::memcmp(got.samples, sent.samples, sizeof sent.samples), 0);
  EXPECT_EQ(got.action, actions::kBackward);
  EXPECT_TRUE(got.walking);
  EXPECT_EQ(got.state, openr::kRunning);

  Health health{};
  health.report.state = openr::kFallen;
  health.report.fallen = true;
  health.report.battery_percent = 55;
  health.report.temperature_c = 41.25;
  health.rejected = 9;
  f.size = seal_frame(f.bytes.data(), kHealth, encode_health(health, f.bytes.data() + kHeaderBytes), 2, kToPc,
                      kKey, kMac);
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  Health h{};
  ASSERT_TRUE(decode_health(v, &h));
  EXPECT_TRUE(h.report.fallen);
  EXPECT_FALSE(h.report.paused);
  EXPECT_EQ(h.report.battery_percent, 55);
  EXPECT_DOUBLE_EQ(h.report.temperature_c, 41.25);
  EXPECT_EQ(h.rejected, 9u);

  std::vector<std::uint8_t> pixels(700, 99);
  CameraChunk chunk{5, 77, 104, 80, 24960 - 700, pixels.data(), 700};
  f.size = seal_frame(f.bytes.data(), kCameraChunk, encode_camera_chunk(chunk, f.bytes.data() + kHeaderBytes),
                      3, kToPc, kKey, kMac);
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  CameraChunk c{};
  ASSERT_TRUE(decode_camera_chunk(v, &c));
  EXPECT_EQ(c.size, 700);
  EXPECT_EQ(c.offset, 24960u - 700u);
  // A chunk reaching past its image is refused.
  chunk.offset = 24960 - 699;
  f.size = seal_frame(f.bytes.data(), kCameraChunk, encode_camera_chunk(chunk, f.bytes.data() + kHeaderBytes),
                      4, kToPc, kKey, kMac);
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  EXPECT_FALSE(decode_camera_chunk(v, &c));
}

TEST(WireCodec, EachKindOfBadFrameIsRefusedForItsReason) {
  const Built good = command_frame(actions::kForward, 1);
  FrameView v{};
  for (int cut = 0; cut < good.size; ++cut) {
    const ParseResult r = parse_frame(good.bytes.data(), cut, &v);
    EXPECT_EQ(r, kNeedMore) << "truncated to " << cut << " bytes: wait for the rest";
  }
  Built f = good;
  f.bytes[0] = 'X';
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadMagic);
  f = good;
  f.bytes[2] = 2;
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadVersion);
  f = good;
  f.bytes[3] = 0x7f;
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadType);
  f = good;
  f.bytes[4] = 0xff;  // oversized: 0x00ff... then 0xffff
  f.bytes[5] = 0xff;
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadLength);
  f = good;
  f.bytes[4] = 9;  // within the bound, but not a command's length
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadLength);
  f = good;
  f.bytes[6] = 1;
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadFlags);
  f = good;
  f.bytes[kHeaderBytes + 1] ^= 0x01;  // damaged in transit
  EXPECT_EQ(parse_frame(f.bytes.data(), f.size, &v), kBadCrc);
  fix_crc(f);  // altered on purpose, CRC fixed: only the MAC notices
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  EXPECT_FALSE(mac_valid(v, kToRobot, kKey, kMac));
  std::uint8_t other_key[kKeyBytes] = {};
  const Built forged = command_frame(actions::kForward, 2, other_key);
  ASSERT_EQ(parse_frame(forged.bytes.data(), forged.size, &v), kParsed);
  EXPECT_FALSE(mac_valid(v, kToRobot, kKey, kMac)) << "made without the session key";
  const Built unauthenticated = command_frame(actions::kForward, 3, nullptr);
  ASSERT_EQ(parse_frame(unauthenticated.bytes.data(), unauthenticated.size, &v), kParsed);
  EXPECT_FALSE(mac_valid(v, kToRobot, kKey, kMac)) << "a zero MAC";
}

TEST(WireCodec, ResynchronisesOnTheNextMagicAfterGarbage) {
  const Built good = command_frame(actions::kSit, 5);
  std::vector<std::uint8_t> stream = {'K', 'x', 0, 1, 'K'};
  stream.insert(stream.end(), good.bytes.begin(), good.bytes.begin() + good.size);
  int at = 0, parsed = 0, bad = 0;
  while (at < static_cast<int>(stream.size())) {
    FrameView v{};
    const ParseResult r = parse_frame(stream.data() + at, static_cast<int>(stream.size()) - at, &v);
    if (r == kNeedMore) break;
    if (r == kParsed) {
      ++parsed;
      at += v.frame_size;
    } else {
      ++bad;
      at += resync_offset(stream.data() + at, static_cast<int>(stream.size()) - at);
    }
  }
  EXPECT_EQ(parsed, 1);
  EXPECT_GE(bad, 1);
}

TEST(WireCodec, PayloadFieldsOutOfRangeAreRefused) {
  Built f = command_frame(actions::kSit, 1);
  f.bytes[kHeaderBytes + 1] = actions::kActionCount;  // no such action
  f.size = seal_frame(f.bytes.data(), kCommand, 8, 1, kToRobot, kKey, kMac);
  FrameView v{};
  ASSERT_EQ(parse_frame(f.bytes.data(), f.size, &v), kParsed);
  Command c{};
  EXPECT_FALSE(decode_command(v, &c));
  EXPECT_FALSE(decode_heartbeat(v, nullptr)) << "another type's decoder refuses it before reading";
}

TEST(ReplayWindow, EachSequenceNumberOnceAndReorderingWithin64) {
  ReplayWindow w;
  EXPECT_FALSE(w.accept(0));
  EXPECT_TRUE(w.accept(1));
  EXPECT_FALSE(w.accept(1));
  EXPECT_TRUE(w.accept(5));
  EXPECT_TRUE(w.accept(3));  // late, not seen before
  EXPECT_FALSE(w.accept(3));
  EXPECT_TRUE(w.accept(2));
  EXPECT_TRUE(w.accept(4));
  EXPECT_FALSE(w.accept(5));
  EXPECT_TRUE(w.accept(100));
  EXPECT_TRUE(w.accept(37));   // 63 behind
  EXPECT_TRUE(w.accept(36));   // 64 behind: the window's last
  EXPECT_FALSE(w.accept(35));  // 65 behind: outside the window, as good as replayed
  EXPECT_FALSE(w.accept(5));
  EXPECT_TRUE(w.accept(1000));
  EXPECT_FALSE(w.accept(100));
}

#ifndef KLOPFDOG_ROBOT_SIDE_ONLY
TEST(Handshake, PcSessionAndTheRobotsComputationsAgree) {
  const std::vector<std::uint8_t> psk(kKey, kKey + 32);
  const ers7_link::OpenSslMac openssl;
  ers7_link::PcSession pc(psk, openssl);
  ers7_link::Frame out{};
  const int hello_size = pc.hello(out, 8, 2);
  FrameView v{};
  ASSERT_EQ(parse_frame(out.data(), hello_size, &v), kParsed);
  Hello hello{};
  ASSERT_TRUE(decode_hello(v, &hello));
  EXPECT_EQ(hello.camera_fps, 8);

  // The robot's side, with its own HMAC.
  Challenge challenge{};
  for (int i = 0; i < kNonceBytes; ++i) challenge.server_nonce[i] = static_cast<std::uint8_t>(200 + i);
  handshake_value(kRobotProofLabel, kKey, 32, hello.client_nonce, challenge.server_nonce, kMac,
                  challenge.robot_proof);
  ers7_link::Frame challenge_frame{};
  const int challenge_size =
      seal_frame(challenge_frame.data(), kChallenge,
                 encode_challenge(challenge, challenge_frame.data() + kHeaderBytes), 0, kToPc, nullptr, kMac);
  ASSERT_EQ(parse_frame(challenge_frame.data(), challenge_size, &v), kParsed);
  const int response_size = pc.answer_challenge(v, out);
  ASSERT_GT(response_size, 0);
  ASSERT_EQ(parse_frame(out.data(), response_size, &v), kParsed);
  Response response{};
  ASSERT_TRUE(decode_response(v, &response));
  std::uint8_t expected[kProofBytes], session_key[kKeyBytes];
  handshake_value(kPcProofLabel, kKey, 32, hello.client_nonce, challenge.server_nonce, kMac, expected);
  EXPECT_EQ(std::memcmp(expected, response.pc_proof, kProofBytes), 0);
  handshake_value(kSessionKeyLabel, kKey, 32, hello.client_nonce, challenge.server_nonce, kMac, session_key);
  EXPECT_EQ(std::memcmp(session_key, pc.session_key(), kKeyBytes), 0);

  // A robot that does not hold the key cannot pass itself off as the dog.
  ers7_link::PcSession pc2(psk, openssl);
  pc2.hello(out, 8, 2);
  challenge.robot_proof[0] ^= 1;
  seal_frame(challenge_frame.data(), kChallenge,
             encode_challenge(challenge, challenge_frame.data() + kHeaderBytes), 0, kToPc, nullptr, kMac);
  ASSERT_EQ(parse_frame(challenge_frame.data(), challenge_size, &v), kParsed);
  EXPECT_EQ(pc2.answer_challenge(v, out), 0);
}
#endif

TEST(KeyAndConfigText, ParseOrRefuse) {
  std::uint8_t key[kMaxKeyBytes];
  EXPECT_EQ(parse_key_text("# lab key\n00112233445566778899aabbccddeeff\n", key), 16);
  EXPECT_EQ(key[15], 0xff);
  EXPECT_EQ(parse_key_text("0011", key), 0) << "too short";
  EXPECT_EQ(parse_key_text("00112233445566778899aabbccddeeffg", key), 0) << "not hex";
  EXPECT_EQ(parse_key_text(std::string(130, 'a').c_str(), key), 0) << "too long";
  openr::LinkConfig config = openr::default_link_config();
  char error[96];
  EXPECT_TRUE(openr::parse_link_config("key = 00112233445566778899aabbccddeeff\ncamera_fps = 5 # slower\n",
                                       &config, error, sizeof error));
  EXPECT_EQ(config.key_size, 16);
  EXPECT_EQ(config.camera_fps, 5);
  EXPECT_EQ(config.camera_scale, 2);
  EXPECT_FALSE(openr::parse_link_config("camera_scale = 3\n", &config, error, sizeof error));
  EXPECT_STREQ(error,
               "line 1: expected key, camera_fps, camera_scale, nonce_seed or report_motion = a valid value");
  EXPECT_TRUE(
      openr::parse_link_config("nonce_seed = 00ff10\nreport_motion = 1\n", &config, error, sizeof error));
  EXPECT_EQ(config.nonce_seed[0], 0x00);
  EXPECT_EQ(config.nonce_seed[1], 0xff);
  EXPECT_EQ(config.nonce_seed[2], 0x10);
  EXPECT_EQ(config.nonce_seed[3], 0x00);
  EXPECT_EQ(config.report_motion, 1);
  EXPECT_FALSE(openr::parse_link_config("nonce_seed = 0g\n", &config, error, sizeof error)) << "not hex";
  EXPECT_FALSE(openr::parse_link_config("nonce_seed = 012\n", &config, error, sizeof error)) << "odd";
  EXPECT_FALSE(openr::parse_link_config("report_motion = 2\n", &config, error, sizeof error));
}
