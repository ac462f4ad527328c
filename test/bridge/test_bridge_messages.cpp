// The message types, their validation and the receiving inbox, without a network.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/convert.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

using bridge::Inbox;

template <class Message>
std::vector<std::uint8_t> encoded(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())), static_cast<int>(bytes.size()));
  return bytes;
}

// Encodes, decodes into a prepared message through the inbox's checks, and
// re-encodes: the bytes must come back identical.
template <class Message>
Message round_trip(const Message& message) {
  const auto bytes = encoded(message);
  Message decoded;
  bridge::prepare(decoded);
  const char* problem = nullptr;
  EXPECT_EQ(bridge::decode_checked(bytes.data(), bytes.size(), decoded, problem), bridge::Verdict::kAccepted)
      << (problem ? problem : "");
  EXPECT_EQ(encoded(decoded), bytes);
  return decoded;
}

lcmt_brain_state brain_state() {
  lcmt_brain_state m;
  bridge::prepare(m);
  m.utime = 96000;
  m.step = 7;
  m.frame_number = 12;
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

TEST(BridgeMessages, EveryTypeRoundTrips) {
  hal::Stimuli stimuli{};
  stimuli[2] = 1.0;
  auto frame = test::make_frame(123456789, 4000, stimuli);
  frame.samples[3].joint_angles[17] = -0.5;
  frame.samples[1].back_rear_touch = 40;
  frame.ball_seen = 1;
  frame.ball_x = 0.25;
  frame.posture = lcmt_sensor_frame::POSTURE_SITTING;
  frame.action = lcmt_action_command::ACTION_SIT;
  const auto frame_back = round_trip(frame);
  EXPECT_EQ(frame_back.samples[3].joint_angles[17], -0.5);
  EXPECT_EQ(frame_back.stimulus_names[7], "chin");

  lcmt_action_command command;
  bridge::prepare(command);
  command.step = 3;
  command.action = lcmt_action_command::ACTION_BACKWARD;
  command.action_name = "backward";
  EXPECT_EQ(round_trip(command).action_name, "backward");

  lcmt_action_event event;
  bridge::prepare(event);
  bridge::to_message(actions::ActionEvent{actions::kRefused, actions::kSit, actions::kFallen, 99}, 5, event);
  EXPECT_EQ(round_trip(event).reason_name, actions::block_name(actions::kFallen));

  lcmt_stimulus_event stimulus_event;
  bridge::prepare(stimulus_event);
  stimulus_event.input = "chin";
  stimulus_event.kind = lcmt_stimulus_event::KIND_OFFSET;
  stimulus_event.previous_value = 1.0;
  round_trip(stimulus_event);

  lcmt_trainer_command trainer;
  bridge::prepare(trainer);
  trainer.kind = lcmt_trainer_command::KIND_MOVE_BALL;
  trainer.ball_position[0] = 0.8;
  trainer.note = "ball to the left";
  round_trip(trainer);

  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "body";
  heartbeat.watchdog = lcmt_heartbeat::WATCHDOG_TRIPPED;
  heartbeat.text = "brain silent for 500 ms";
  round_trip(heartbeat);

  const auto state = round_trip(brain_state());
  EXPECT_EQ(state.inhibitory[0][0], -0.2);
}

TEST(BridgeMessages, SensorFrameConvertsFromAndToTheHal) {
  hal::SensorUpdate frame;
  frame.utime = 64000;
  frame.frame_number = 8;
  frame.sample_count = 4;
  frame.samples[2].paw_contact[1] = true;
  frame.samples[3].head_touch = 30;
  frame.posture = hal::Posture::kLying;
  frame.action = actions::kStand;
  frame.action_finished = false;
  hal::Stimuli stimuli{};
  stimuli[static_cast<int>(hal::Stimulus::kHead)] = 1.0;
  lcmt_sensor_frame message;
  bridge::prepare(message);
  bridge::to_message(frame, stimuli, message);
  EXPECT_EQ(bridge::validate(message), nullptr);
  hal::SensorUpdate back;
  hal::Stimuli back_stimuli{};
  bridge::from_message(round_trip(message), back, back_stimuli);
  EXPECT_EQ(back.utime, 64000);
  EXPECT_TRUE(back.samples[2].paw_contact[1]);
  EXPECT_EQ(back.latest().head_touch, 30);
  EXPECT_EQ(back.posture, hal::Posture::kLying);
  EXPECT_EQ(back.action, actions::kStand);
  EXPECT_FALSE(back.action_finished);
  EXPECT_EQ(back_stimuli, stimuli);
}

TEST(BridgeMessages, ValidationRefusesBadValues) {
  const auto refused = [](const lcmt_sensor_frame& m) { return bridge::validate(m) != nullptr; };
  auto frame = test::make_frame(0, 0);
  EXPECT_FALSE(refused(frame));
  auto f = frame;
  f.stimuli[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(refused(f));
  f = frame;
  f.schema_version = 2;
  EXPECT_TRUE(refused(f));
  f = frame;
  f.sample_count = 5;
  EXPECT_TRUE(refused(f));
  f = frame;
  f.posture = 9;
  EXPECT_TRUE(refused(f));
  f = frame;
  f.action = 17;
  EXPECT_TRUE(refused(f));
  f = frame;
  std::swap(f.stimulus_names[0], f.stimulus_names[1]);
  EXPECT_TRUE(refused(f));
  f = frame;
  f.samples[0].accelerometer[0] = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refused(f));

  lcmt_action_command command;
  bridge::prepare(command);
  EXPECT_EQ(bridge::validate(command), nullptr);
  command.action = lcmt_action_command::ACTION_SIT;  // name still "none"
  EXPECT_NE(bridge::validate(command), nullptr);

  lcmt_trainer_command trainer;
  bridge::prepare(trainer);
  trainer.kind = lcmt_trainer_command::KIND_PRESS;
  trainer.sensor = "tail";
  EXPECT_NE(bridge::validate(trainer), nullptr);
  trainer.sensor = "back_rear";
  EXPECT_EQ(bridge::validate(trainer), nullptr);

  auto state = brain_state();
  state.selected_action = "forward";
  EXPECT_NE(bridge::validate(state), nullptr);
}

// A study's trial mark is read for its time and note only: a mark from an older session
// log that carries the last press's sensor still counts; one without a note does not.
TEST(BridgeMessages, AStudyMarkIsCheckedForItsNoteOnly) {
  lcmt_trainer_command mark;
  bridge::prepare(mark);
  mark.kind = lcmt_trainer_command::KIND_HAND_AWAY;
  mark.sensor = "back_front";
  mark.note = "event=start subject=1";
  EXPECT_NE(bridge::validate(mark), nullptr);
  const auto bytes = encoded(mark);
  lcmt_trainer_command decoded;
  const char* problem = nullptr;
  EXPECT_EQ(bridge::decode_checked(bytes.data(), bytes.size(), decoded, problem, bridge::validate_study_mark),
            bridge::Verdict::kAccepted);
  EXPECT_EQ(decoded.note, mark.note);
  EXPECT_EQ(bridge::decode_checked(bytes.data(), bytes.size(), decoded, problem), bridge::Verdict::kInvalid);

  mark.note.clear();
  const auto no_note = encoded(mark);
  EXPECT_EQ(
      bridge::decode_checked(no_note.data(), no_note.size(), decoded, problem, bridge::validate_study_mark),
      bridge::Verdict::kInvalid);
  EXPECT_EQ(
      bridge::decode_checked(bytes.data(), bytes.size() / 2, decoded, problem, bridge::validate_study_mark),
      bridge::Verdict::kTruncated);
}

TEST(BridgeMessages, InboxCountsAndDropsEveryKindOfBadMessage) {
  int delivered = 0;
  int dropped = 0;
  Inbox<lcmt_sensor_frame> inbox(
      nullptr, "SENSOR_FRAME", [&](const lcmt_sensor_frame&) { ++delivered; },
      [&](const char*) { ++dropped; });
  const auto good = encoded(test::make_frame(0, 0));
  EXPECT_TRUE(inbox.accept(good.data(), good.size()));

  EXPECT_FALSE(inbox.accept(good.data(), good.size() / 2));  // truncated
  EXPECT_FALSE(inbox.accept(good.data(), 3));                // too short for a fingerprint
  auto longer = good;
  longer.resize(good.size() + 10, 0);
  EXPECT_FALSE(inbox.accept(longer.data(), longer.size()));  // bytes left over
  std::vector<std::uint8_t> huge(100000, 0xAB);
  EXPECT_FALSE(inbox.accept(huge.data(), huge.size()));  // oversized
  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "body";
  const auto other_type = encoded(heartbeat);
  EXPECT_FALSE(inbox.accept(other_type.data(), other_type.size()));  // wrong type
  auto bad_frame = test::make_frame(0, 0);
  bad_frame.stimuli[0] = 2.0;
  const auto invalid = encoded(bad_frame);
  EXPECT_FALSE(inbox.accept(invalid.data(), invalid.size()));  // invalid

  // A corrupt string length inside an otherwise well-formed frame: std::string
  // would throw; the inbox counts it as corrupt.
  auto corrupt = good;
  const std::size_t name_length_at = good.size() - (4 + 5);  // the length of "chin\0", the last string
  corrupt[name_length_at] = 0xFF;
  EXPECT_FALSE(inbox.accept(corrupt.data(), corrupt.size()));

  std::mt19937 random(7);
  for (int i = 0; i < 2000; ++i) {  // random garbage, some with the right fingerprint
    std::vector<std::uint8_t> noise(random() % 2000);
    for (auto& b : noise) b = static_cast<std::uint8_t>(random());
    if (i % 2 && noise.size() >= 8) std::copy(good.begin(), good.begin() + 8, noise.begin());
    inbox.accept(noise.data(), noise.size());
  }
  EXPECT_TRUE(inbox.accept(good.data(), good.size()));
  const auto& c = inbox.counters();
  EXPECT_EQ(c.received, 2009);
  EXPECT_EQ(c.accepted, 2);
  EXPECT_EQ(delivered, 2);
  EXPECT_EQ(dropped, 2007);
  EXPECT_EQ(c.dropped(), 2007);
  EXPECT_GE(c.truncated, 2);
  EXPECT_GE(c.oversized, 2);
  EXPECT_GE(c.wrong_type, 2);
  EXPECT_GE(c.invalid, 1);
}

// Writes a big-endian integer of `width` bytes at `at`, as LCM encodes it.
void put_big_endian(std::vector<std::uint8_t>& bytes, std::size_t at, std::int64_t value, int width) {
  for (int i = width - 1; i >= 0; --i, value >>= 8) bytes[at + static_cast<std::size_t>(i)] = value & 0xFF;
}

template <class Message>
bridge::Verdict verdict(const std::vector<std::uint8_t>& bytes) {
  Message decoded;
  bridge::prepare(decoded);
  const char* problem = nullptr;
  return bridge::decode_checked(bytes.data(), bytes.size(), decoded, problem);
}

// The walk that checks lengths before decoding covers exactly what each type encodes.
template <class Message>
void expect_walk_covers(const Message& message) {
  const auto bytes = encoded(message);
  std::size_t walked = 0;
  EXPECT_EQ(bridge::wire_shape<Message>(bytes.data(), bytes.size(), &walked), bridge::WireShape::kFits)
      << Message::getTypeName();
  EXPECT_EQ(walked, bytes.size()) << Message::getTypeName() << ": wire_check.hpp's walk is not the schema's";
}

// A camera picture as a web session publishes it: a (tiny) JPEG's bytes.
lcmt_camera_image camera_image() {
  lcmt_camera_image picture;
  bridge::prepare(picture);
  picture.width = 208;
  picture.height = 160;
  picture.format = "jpeg";
  picture.data = {0xFF, 0xD8, 0x00, 0x11, 0xFF, 0xD9};
  picture.size = static_cast<std::int32_t>(picture.data.size());
  return picture;
}

TEST(BridgeMessages, TheLengthWalkMatchesEveryType) {
  lcmt_sensor_sample sample;
  bridge::prepare(sample);
  expect_walk_covers(sample);
  expect_walk_covers(test::make_frame(1, 2));
  lcmt_action_command command;
  bridge::prepare(command);
  expect_walk_covers(command);
  lcmt_action_event event;
  bridge::prepare(event);
  expect_walk_covers(event);
  lcmt_stimulus_event stimulus_event;
  bridge::prepare(stimulus_event);
  stimulus_event.input = "chin";
  expect_walk_covers(stimulus_event);
  lcmt_trainer_command trainer;
  bridge::prepare(trainer);
  trainer.note = "a note";
  expect_walk_covers(trainer);
  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "brain";
  expect_walk_covers(heartbeat);
  lcmt_link_health link;
  bridge::prepare(link);
  link.robot = "192.168.1.20:54321";
  expect_walk_covers(link);
  expect_walk_covers(brain_state());
  lcmt_brain_select select;
  bridge::prepare(select);
  select.set = "natural";
  expect_walk_covers(select);
  lcmt_brain_installed installed;
  bridge::prepare(installed);
  installed.set = "natural";
  installed.us = "head+chin";
  expect_walk_covers(installed);
  expect_walk_covers(camera_image());
}

TEST(BridgeMessages, ACameraPictureIsAJpegOfBoundedSize) {
  auto picture = camera_image();
  EXPECT_EQ(verdict<lcmt_camera_image>(encoded(picture)), bridge::Verdict::kAccepted);
  picture.data[0] = 0x89;  // a PNG's first byte: not a JPEG
  EXPECT_EQ(verdict<lcmt_camera_image>(encoded(picture)), bridge::Verdict::kInvalid);
  picture = camera_image();
  picture.format = "png";
  EXPECT_EQ(verdict<lcmt_camera_image>(encoded(picture)), bridge::Verdict::kInvalid);
  picture = camera_image();
  picture.width = 0;
  EXPECT_EQ(verdict<lcmt_camera_image>(encoded(picture)), bridge::Verdict::kInvalid);
  picture = camera_image();
  picture.data.resize(bridge::kCameraImageMaxBytes + 1, 0);  // past the capacity: refused before decoding
  picture.size = static_cast<std::int32_t>(picture.data.size());
  EXPECT_NE(verdict<lcmt_camera_image>(encoded(picture)), bridge::Verdict::kAccepted);
}

TEST(BridgeMessages, SampleAndLinkHealthValidate) {
  lcmt_sensor_sample sample = test::make_frame(0, 0).samples[0];
  EXPECT_EQ(verdict<lcmt_sensor_sample>(encoded(sample)), bridge::Verdict::kAccepted);
  sample.chin = 2;
  EXPECT_EQ(verdict<lcmt_sensor_sample>(encoded(sample)), bridge::Verdict::kInvalid);

  lcmt_link_health link;
  bridge::prepare(link);
  link.robot = "aibo:54321";
  EXPECT_EQ(verdict<lcmt_link_health>(encoded(link)), bridge::Verdict::kAccepted);
  link.battery_percent = 101;
  EXPECT_EQ(verdict<lcmt_link_health>(encoded(link)), bridge::Verdict::kInvalid);
  link.battery_percent = 50;
  link.round_trip_ms = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(verdict<lcmt_link_health>(encoded(link)), bridge::Verdict::kInvalid);
}

// String lengths of 0, -1 and INT32_MIN: LCM's decode hands length - 1 to
// std::string (which throws, or for INT32_MIN overflows an int first). Each is
// refused as corrupt before decoding.
TEST(BridgeMessages, ImpossibleStringLengthsAreCorruptBeforeDecoding) {
  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "body";
  const auto good = encoded(heartbeat);
  ASSERT_EQ(verdict<lcmt_heartbeat>(good), bridge::Verdict::kAccepted);
  const std::size_t process_length_at = 8 + 8 + 4;
  for (const std::int64_t length : {0LL, -1LL, -2147483648LL, 2147483647LL}) {
    auto corrupt = good;
    put_big_endian(corrupt, process_length_at, length, 4);
    std::size_t walked = 0;
    EXPECT_EQ(bridge::wire_shape<lcmt_heartbeat>(corrupt.data(), corrupt.size(), &walked),
              bridge::WireShape::kCorrupt)
        << length;
    EXPECT_EQ(verdict<lcmt_heartbeat>(corrupt), bridge::Verdict::kTruncated) << length;
  }
}

// LCM's decode neither checks a string's NUL nor looks for one inside; such a
// string was accepted, and encoded back shorter or different (a C reader of the
// log cuts it at the first NUL).
TEST(BridgeMessages, AStringEndsInItsOnlyNul) {
  lcmt_heartbeat heartbeat;
  bridge::prepare(heartbeat);
  heartbeat.process = "body";
  heartbeat.text = "brain silent";
  const auto good = encoded(heartbeat);
  const std::size_t text_at = good.size() - (std::string("brain silent").size() + 1);
  auto unterminated = good;
  unterminated.back() = 'x';
  EXPECT_EQ(verdict<lcmt_heartbeat>(unterminated), bridge::Verdict::kTruncated);
  auto inner_nul = good;
  inner_nul[text_at + 5] = 0;
  EXPECT_EQ(verdict<lcmt_heartbeat>(inner_nul), bridge::Verdict::kTruncated);
  EXPECT_EQ(verdict<lcmt_heartbeat>(good), bridge::Verdict::kAccepted);
}

// A brain state's array counts: negative ones made std::vector throw, large ones
// allocated up to 32767 strings before the bytes behind them were counted.
TEST(BridgeMessages, BrainStateArrayCountsAreBoundedBeforeDecoding) {
  const auto good = encoded(brain_state());
  const std::size_t num_inputs_at = 8 + 8 + 4 + 8 + 8 + (4 + 10) + 1;  // after "klopf1988\0" and restarted
  ASSERT_EQ(good[num_inputs_at + 1], 2);
  auto negative = good;
  put_big_endian(negative, num_inputs_at, -1, 2);
  EXPECT_EQ(verdict<lcmt_brain_state>(negative), bridge::Verdict::kTruncated);
  auto huge = good;
  put_big_endian(huge, num_inputs_at, 32767, 2);
  EXPECT_EQ(bridge::wire_shape<lcmt_brain_state>(huge.data(), huge.size()), bridge::WireShape::kOverCapacity);
  EXPECT_EQ(verdict<lcmt_brain_state>(huge), bridge::Verdict::kInvalid);
  auto one_more = good;
  put_big_endian(one_more, num_inputs_at, 3, 2);  // the bytes of a third name are not there
  EXPECT_EQ(verdict<lcmt_brain_state>(one_more), bridge::Verdict::kTruncated);
}

TEST(BridgeChannels, DogPrefixesEveryChannel) {
  const bridge::Channels plain;
  EXPECT_EQ(plain.sensor_frame, "SENSOR_FRAME");
  EXPECT_EQ(plain.brain_heartbeat, "BRAIN_HEARTBEAT");
  const bridge::Channels rex("rex");
  for (const auto* name :
       {&rex.sensor_frame, &rex.action_command, &rex.action_event, &rex.stimulus_event, &rex.brain_state,
        &rex.trainer_command, &rex.brain_heartbeat, &rex.body_heartbeat}) {
    EXPECT_EQ(name->rfind("rex/", 0), 0u) << *name;
  }
  EXPECT_THROW(bridge::Channels("two words"), std::invalid_argument);
  EXPECT_THROW(bridge::Channels("a/b"), std::invalid_argument);
}

TEST(BridgeTransport, UrlComesFromOptionThenEnvironmentThenDefault) {
  ::unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(bridge::resolve_lcm_url(""), "udpm://239.255.76.67:7667?ttl=0");
  ::setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7700?ttl=0", 1);
  EXPECT_EQ(bridge::resolve_lcm_url(""), "udpm://239.255.76.67:7700?ttl=0");
  EXPECT_EQ(bridge::resolve_lcm_url("udpm://239.255.76.67:7701?ttl=1"), "udpm://239.255.76.67:7701?ttl=1");
  ::unsetenv("LCM_DEFAULT_URL");
}

TEST(BridgeTransport, MulticastRouteIsThere) {
  // The bridge.multicast_route fixture guarantees this; a failure names the fix.
  EXPECT_EQ(bridge::multicast_route_problem(bridge::kDefaultLcmUrl), "");
  EXPECT_EQ(bridge::multicast_route_problem("memq://"), "");
  EXPECT_NE(bridge::multicast_route_problem("udpm://not-an-address:7667"), "");
}

}  // namespace
}  // namespace klopfdog
