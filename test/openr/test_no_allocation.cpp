// No heap allocation after DoStart: the objects, the stand-in and the simulated dog
// over 60 s of simulated time, walking, sitting, standing, with heartbeats, frames
// taken from the link, and the socket endpoint listening.
#include <gtest/gtest.h>
#include <malloc.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include "../support/allocation_counter.hpp"
#include "emulated_dog.hpp"
#include "openr_host/recorders.hpp"

using namespace klopfdog;

TEST(OpenrNoAllocation, SixtySecondsAfterDoStartAllocateNothing) {
  test::EmulatedDog dog({.boot = false});
  const std::size_t heap_before = mallinfo2().uordblks;
  dog.boot();
  const std::size_t heap_at_start = mallinfo2().uordblks;
  std::printf(
      "heap fixed by DoInit + DoStart (object, regions, stand-in buffers): %zu bytes; sizeof(KlopfBody) "
      "%zu\n",
      heap_at_start - heap_before, sizeof(KlopfBody));
  dog.run_until_running();
  // The joint log and the speaker's WAV write every frame: into buffers made up front.
  const std::string log_path = "/tmp/klopfdog_no_allocation_" + std::to_string(::getpid());
  openr_host::JointLog joint_log(log_path + ".csv");
  openr_host::SpeakerWav speaker_wav(log_path + ".wav");
  dog.runtime.set_joint_log(&joint_log);
  dog.runtime.set_speaker_wav(&speaker_wav);

  test::AllocationScope scope;
  const actions::Action plan[] = {actions::kForward, actions::kSit, actions::kStand, actions::kBackward,
                                  actions::kStop};
  long events_taken = 0;
  const long frames_before = dog.body->sensor_frames();
  for (int second = 0; second < 60; ++second) {
    const actions::Action action = plan[second / 4 % 5];
    for (int cycle = 0; cycle < 31; ++cycle) {
      if (cycle % 3 == 0) dog.command(action);
      if (cycle % 10 == 0) dog.post(openr::kCommandHeartbeat);
      dog.runtime.cycle();
      actions::ActionEvent event;
      while (dog.body->link().take_action_event(&event)) ++events_taken;
    }
  }
  EXPECT_EQ(scope.count(), 0) << (test::counts_malloc() ? "malloc and new" : "operator new") << " counted";
  dog.runtime.set_joint_log(nullptr);
  dog.runtime.set_speaker_wav(nullptr);
  // The work counted: a sensor frame a cycle (handed to the socket endpoint, with no PC
  // connected; the mailbox gets none), and the plan's action events.
  EXPECT_EQ(dog.body->sensor_frames() - frames_before, 60 * 31);
  EXPECT_GE(events_taken, 15) << "the plan changes action 15 times";
}
