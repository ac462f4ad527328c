// The on-robot objects on the host stand-in, with the simulated dog behind the
// OVirtualRobotComm port: the emulator without its wall clock, for tests.
#pragma once

#include <KlopfBody.h>
#include <KlopfBodyStub.h>

#include <stdexcept>

#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/dog_world.hpp"
#include "klopfdog/sim/sim_robot_comm.hpp"
#include "openr_host/runtime.hpp"

namespace klopfdog::test {

struct EmulatedDogOptions {
  motion::Motion initial = motion::kStand;  // kLie: the dog starts lying down
  bool camera = false;
  bool boot = true;
};

inline sim::DogWorldConfig world_config(motion::Motion initial) {
  sim::DogWorldConfig config;
  motion::MotionGenerator generator(initial);
  generator.next_frame(config.initial_joints.data());
  return config;
}

inline openr_host::RuntimeConfig runtime_config() {
  openr_host::RuntimeConfig config;
  config.connect_cfg = KLOPFDOG_OPENR_CONF_DIR "/CONNECT.CFG";
  config.listen_port_override = 0;  // any free loopback port: tests run in parallel
  config.print_log = false;
  return config;
}

struct EmulatedDog {
  explicit EmulatedDog(EmulatedDogOptions options = {})
      : world(world_config(options.initial)), port(world, {options.camera}), runtime(runtime_config(), port) {
    runtime.add_object(KlopfBody_object_type());
    if (options.boot) boot();
  }
  void boot() {
    runtime.boot();
    body = dynamic_cast<KlopfBody*>(runtime.object("KlopfBody"));
    if (body == nullptr) throw std::logic_error("no KlopfBody");
  }
  void run_s(double seconds) {
    const int cycles = static_cast<int>(seconds * 1000.0 / ers7::kSensorUpdateMs + 0.5);
    for (int i = 0; i < cycles; ++i) runtime.cycle();
  }
  void post(openr::LinkCommandKind kind, actions::Action action = actions::kNone) {
    body->link().post_command({kind, action});
  }
  void command(actions::Action action) { post(openr::kCommandAction, action); }
  // Runs while repeating the command every 96 ms, as a brain does.
  void run_commanding_s(double seconds, actions::Action action) {
    const int cycles = static_cast<int>(seconds * 1000.0 / ers7::kSensorUpdateMs + 0.5);
    for (int i = 0; i < cycles; ++i) {
      if (i % 3 == 0) command(action);
      runtime.cycle();
    }
  }
  const sim::BodyState& torso() const { return world.sensors().torso; }
  // Runs until the body carries out actions (start-up done), at most 5 s.
  void run_until_running() {
    for (int i = 0; i < 160 && body->state() != openr::kRunning; ++i) runtime.cycle();
  }

  sim::DogWorld world;
  sim::SimRobotComm port;
  openr_host::Runtime runtime;
  KlopfBody* body = nullptr;
};

}  // namespace klopfdog::test
