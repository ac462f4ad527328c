// No heap allocation on the robot's side of a live session: the object, its link
// transport (handshake done, MACs both ways, sensor frames, health, events, pongs and
// the camera stream downscaled, chunked and sent) and the stand-in, over 20 s of cycles.
// The camera layers are handed to the link as NotifyImage does, from fixed planes: the
// simulated camera's renderer (OSMesa, OpenCV) allocates, and a real dog has none. The
// PC here seals with the robot's own HMAC, which allocates nothing either, and
// discards what it receives.
#include <gtest/gtest.h>

#include <cstdio>

// First: it orders the system's socket headers and the SDK's (their IPPROTO_ names).
#include "wall_dog.hpp"

#include "../openr/emulated_dog.hpp"
#include "../support/allocation_counter.hpp"
#include "robot_client.hpp"

using namespace klopfdog;

TEST(Ers7LinkNoAllocation, ALiveSessionWithTheCameraAllocatesNothingOnTheRobot) {
  const auto key = test::test_key();
  openr::LinkConfig config = openr::default_link_config();
  std::copy(key.begin(), key.end(), config.key);
  config.key_size = static_cast<int>(key.size());
  KlopfBody::use_link_config(config);
  test::EmulatedDog dog;
  static std::uint8_t y[ers7::kCameraWidth * ers7::kCameraHeight], cr[sizeof y], cb[sizeof y];
  std::fill(std::begin(y), std::end(y), 120);
  std::fill(std::begin(cr), std::end(cr), 128);
  std::fill(std::begin(cb), std::end(cb), 128);
  const openr::CameraLayer layer{0, ers7::kCameraWidth, ers7::kCameraHeight, ers7::kCameraWidth, y, cr, cb};
  dog.runtime.poll_network(0);
  test::RobotClient pc(dog.runtime.bound_port(openr::kLinkPort), key, /*builtin_mac=*/true);
  const auto cycle = [&] {
    dog.runtime.poll_network(1);
    dog.body->link().on_camera_layer(layer);
    dog.runtime.cycle();
  };
  ASSERT_TRUE(pc.handshake(cycle, /*camera_fps=*/8, /*camera_scale=*/2));
  dog.run_until_running();
  for (int i = 0; i < 60; ++i) cycle(), pc.drain();  // every buffer in use once

  long received = 0;
  const long images_before = dog.body->transport().camera_images_sent();
  const long frames_before = dog.body->link().sensor_frames();
  const actions::Action plan[] = {actions::kForward, actions::kStop, actions::kBackward, actions::kStand};
  test::AllocationScope scope;
  for (int i = 0; i < 20 * 31; ++i) {
    if (i % 3 == 0) pc.send_command(plan[i / 124 % 4]);
    if (i % 3 == 1) pc.heartbeat(static_cast<std::uint64_t>(i));
    cycle();
    received += pc.drain();
  }
  const long allocations = scope.count();
  EXPECT_EQ(allocations, 0) << (test::counts_malloc() ? "malloc and new" : "operator new") << " counted";
  EXPECT_TRUE(dog.body->transport().authenticated());
  EXPECT_GE(dog.body->transport().camera_images_sent() - images_before, 100)
      << "the camera streamed all along";
  EXPECT_EQ(dog.body->transport().rejected_total(), 0);
  // The work counted: a sensor frame a cycle posted to the link, and bytes to the PC.
  EXPECT_GE(dog.body->link().sensor_frames() - frames_before, 20 * 31);
  EXPECT_GT(received, 20 * 31 * 100) << "sensor frames, health and the camera stream reached the PC";
  std::printf("20 s of a live session: %ld bytes to the PC, %ld allocations on the robot\n", received,
              allocations);
}

// The PC's side: the body process's frame path through the ers7 backend (read_update,
// command, wait_for_update, link_health) allocates nothing on its thread, against the
// emulated dog in wall-clock time. The backend's network thread seals and checks
// every frame with OpenSSL, whose HMAC contexts come from the heap; it is counted and
// reported, not asserted.
TEST(Ers7LinkNoAllocation, TheBackendsFramePathAllocatesNothingOnTheBodysThread) {
  const auto key = test::test_key();
  test::WallDog dog(key);
  ASSERT_TRUE(dog.wait_until([](test::EmulatedDog& d) { return d.body->state() == openr::kRunning; },
                             std::chrono::seconds(8)));
  ers7_link::Ers7BodyConfig config;
  config.port = dog.port();
  config.key = key;
  config.camera_fps = 0;
  ers7_link::Ers7Body body(config);
  ASSERT_TRUE(body.configure().ok());
  ASSERT_TRUE(body.start().ok());
  hal::SensorUpdate frame;
  long frames = 0;
  const actions::Action plan[] = {actions::kForward, actions::kStop, actions::kBackward, actions::kStand};
  const auto run = [&](std::chrono::milliseconds how_long) {
    const auto until = std::chrono::steady_clock::now() + how_long;
    for (int i = 0; std::chrono::steady_clock::now() < until; ++i) {
      body.wait_for_update(std::chrono::milliseconds(10));
      while (body.read_update(frame)) ++frames;
      if (i % 10 == 0) body.command(plan[i / 300 % 4]);
      (void)body.link_health();
    }
  };
  run(std::chrono::milliseconds(1500));  // the link up, every buffer used once
  ASSERT_EQ(body.link_health().state, ers7_link::LinkState::kUp);
  const long frames_before = frames;
  const long long sent_before = body.link_health().commands_sent_at_once;
  test::ThreadAllocationScope on_this_thread;
  test::AllocationScope everywhere;
  run(std::chrono::seconds(5));
  const long mine = on_this_thread.count(), all = everywhere.count();
  EXPECT_EQ(mine, 0) << (test::counts_malloc() ? "malloc and new" : "operator new")
                     << " counted on the body's thread";
  EXPECT_GE(frames - frames_before, 140) << "a frame every 32 ms";
  EXPECT_GE(body.link_health().commands_sent_at_once - sent_before, 10)
      << "commands sealed and sent on this thread (the HMAC included) were among what was counted";
  std::printf(
      "5 s of the ers7 backend: %ld frames, %ld allocations on the body's thread, %ld on the others "
      "(the link's network thread and the emulated dog), %.1f per frame\n",
      frames - frames_before, mine, all - mine,
      static_cast<double>(all - mine) / static_cast<double>(frames - frames_before));
}
