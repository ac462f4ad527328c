// The ers7 backend's lifecycle on its own, with no dog listening: every transition,
// the refused ones, and a configuration it will not run with.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "klopfdog/ers7_link/ers7_body.hpp"

using namespace klopfdog;
using hal::Health;

namespace {

ers7_link::Ers7BodyConfig no_dog() {
  ers7_link::Ers7BodyConfig config;
  config.host = "127.0.0.1";
  config.port = 9;  // discard: nothing listens, so the link keeps connecting
  config.key = std::vector<std::uint8_t>(32, 0x5a);
  return config;
}

void expect_refused(const hal::Result& result, const ers7_link::Ers7Body& body, Health stays,
                    const std::string& says) {
  EXPECT_EQ(result.code, hal::ResultCode::kFailure);
  EXPECT_EQ(result.reason, says);
  EXPECT_EQ(body.health(), stays);
}

}  // namespace

TEST(Ers7BodyLifecycle, EveryTransitionInOrderSucceeds) {
  ers7_link::Ers7Body body(no_dog());
  hal::SensorUpdate update;
  EXPECT_EQ(body.health(), Health::kUnconfigured);
  ASSERT_TRUE(body.configure().ok());
  EXPECT_EQ(body.health(), Health::kConfigured);
  ASSERT_TRUE(body.start().ok());
  EXPECT_EQ(body.health(), Health::kRunning);
  EXPECT_FALSE(body.read_update(update)) << "no dog, no update";
  ASSERT_TRUE(body.stop().ok());
  EXPECT_EQ(body.health(), Health::kStopped);
  ASSERT_TRUE(body.start().ok()) << "start may follow stop";
  EXPECT_EQ(body.health(), Health::kRunning);
  ASSERT_TRUE(body.shutdown().ok()) << "shutdown stops a running body";
  EXPECT_EQ(body.health(), Health::kShutDown);
  EXPECT_FALSE(body.read_update(update));
}

TEST(Ers7BodyLifecycle, TransitionsInTheWrongStateAreRefused) {
  ers7_link::Ers7Body body(no_dog());
  expect_refused(body.start(), body, Health::kUnconfigured, "cannot start a body that is unconfigured");
  expect_refused(body.stop(), body, Health::kUnconfigured, "cannot stop a body that is unconfigured");
  ASSERT_TRUE(body.configure().ok());
  expect_refused(body.configure(), body, Health::kConfigured, "cannot configure a body that is configured");
  expect_refused(body.stop(), body, Health::kConfigured, "cannot stop a body that is configured");
  ASSERT_TRUE(body.start().ok());
  expect_refused(body.start(), body, Health::kRunning, "cannot start a body that is running");
  ASSERT_TRUE(body.stop().ok());
  expect_refused(body.stop(), body, Health::kStopped, "cannot stop a body that is stopped");
  ASSERT_TRUE(body.shutdown().ok());
  expect_refused(body.shutdown(), body, Health::kShutDown, "cannot shut down a body that is shut down");
  expect_refused(body.start(), body, Health::kShutDown, "cannot start a body that is shut down");
}

TEST(Ers7BodyLifecycle, AConfigurationItCannotRunWithIsAFailure) {
  ers7_link::Ers7BodyConfig short_key = no_dog();
  short_key.key.resize(8);
  ers7_link::Ers7Body keyless(short_key);
  expect_refused(keyless.configure(), keyless, Health::kUnconfigured, "the link key must be 16 to 64 bytes");
  expect_refused(keyless.start(), keyless, Health::kUnconfigured, "cannot start a body that is unconfigured");

  ers7_link::Ers7BodyConfig odd_scale = no_dog();
  odd_scale.camera_scale = 3;
  ers7_link::Ers7Body scaled(odd_scale);
  expect_refused(scaled.configure(), scaled, Health::kUnconfigured, "camera scale must be 1, 2 or 4");

  ers7_link::Ers7BodyConfig fast = no_dog();
  fast.camera_fps = 31;
  ers7_link::Ers7Body camera(fast);
  expect_refused(camera.configure(), camera, Health::kUnconfigured, "camera fps 0..30");
}
