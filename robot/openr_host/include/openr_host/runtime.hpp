// Host only: the runtime that stands in for Aperios. It makes the objects, calls
// their lifecycle in OPEN-R's order, wires them to the robot as CONNECT.CFG says,
// runs the 32 ms cycle against an OVirtualRobotComm, and carries the ANT stack's
// TCP endpoints on real sockets. It records the calls that change the robot (motor
// power, joint gains, command buffers) and lets tests set the battery, the
// temperature and press the chest's pause button.
//
// Single-threaded: everything, sockets included, runs inside cycle() and
// poll_network(). After boot() nothing allocates (the call log is reserved).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <OPENR/OPower.h>

#include "openr_host/object_type.hpp"
#include "openr_host/virtual_robot_comm.hpp"

namespace openr_host {

enum class CallKind {
  kInit,
  kStart,
  kStop,
  kDestroy,
  kMotorPowerOn,
  kMotorPowerOff,
  kSetJointGain,
  kEnableJointGain,
  kDisableJointGain,
  kCommandBuffer
};
const char* call_name(CallKind kind);

struct Call {
  CallKind kind;
  int joint;           // ers7::Joint for the gain calls, -1 otherwise
  std::int64_t cycle;  // the runtime's 32 ms cycle when it happened
};

struct RuntimeConfig {
  std::string connect_cfg;        // path of CONNECT.CFG
  int listen_port_override = -1;  // -1: the port the object asks for; 0: any free port; else that port
  std::size_t call_log_capacity = 1 << 16;
  bool print_log = true;  // OSYSLOG / OSYSPRINT on standard output, each line prefixed "[ObjectName] "
};

struct Impl;  // the runtime's insides (src/internal.hpp)
class JointLog;
class SpeakerWav;

class Runtime {
 public:
  Runtime(RuntimeConfig config, OVirtualRobotComm& robot);
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  void add_object(const ObjectType& type);
  void init();   // makes the objects, DoInit on each, then wires CONNECT.CFG
  void start();  // DoStart on each
  void boot() {
    init();
    start();
  }
  void stop();     // DoStop on each
  void destroy();  // DoDestroy on each, and deletes them
  void shutdown() {
    stop();
    destroy();
  }

  // One 32 ms cycle: sockets, then four 8 ms frames (each effector connection plays
  // the next frame of its buffer, the speaker 8 ms of sound; a finished buffer's Ready),
  // then the sensor vector of those four frames (and a camera image when due) to ready
  // observers, then the power observers (src/cycle.cpp).
  void cycle();
  // Completes what the network can; waits up to timeout_ms for it.
  void poll_network(int timeout_ms);

  OObject* object(std::string_view name) const;
  const std::vector<Call>& calls() const { return calls_; }
  const PowerState& power() const { return power_; }
  std::int64_t cycles() const { return cycle_; }
  std::int64_t frames() const;                                      // 8 ms frames played
  long sensor_frames_withheld() const { return sensor_withheld_; }  // no AssertReady: nothing sent
  long effector_underruns() const { return effector_underruns_; }   // nothing queued to play
  int bound_port(int robot_port) const;  // where an endpoint that asked for robot_port listens; -1 if none

  void set_battery_percent(int percent) { battery_percent_ = percent; }
  void set_temperature_c(double celsius) { temperature_c_ = celsius; }
  void press_pause_button();  // toggles the pause, as the ERS-7's chest button does
  bool paused() const { return paused_; }
  // OPENR::Shutdown was called: the emulator ends the run (stop, destroy) cleanly.
  bool shutdown_requested() const;
  OPowerStatus power_status() const;  // as OPENR::GetPowerStatus reports it
  // Observability: what each 8 ms frame's joints are, and what the speaker plays.
  void set_joint_log(JointLog* log) { joint_log_ = log; }
  void set_speaker_wav(SpeakerWav* wav) { speaker_wav_ = wav; }

  static Runtime* current();

  // The stand-in's API calls these (src/).
  Impl& impl() { return *impl_; }
  void record(CallKind kind, int joint = -1);
  void set_motor_power(bool on);
  PowerState& power_state() { return power_; }
  OVirtualRobotComm& robot() { return *robot_; }
  int battery_percent() const { return battery_percent_; }
  double temperature_c() const { return temperature_c_; }
  bool print_log() const { return config_.print_log; }

 private:
  void play_speaker_frame();
  void deliver_mic(longword frame_number);
  void record_joints(OSensorFrameVectorData& sensors, int sample);
  void watch_power();

  RuntimeConfig config_;
  OVirtualRobotComm* robot_;
  std::unique_ptr<Impl> impl_;
  std::vector<Call> calls_;
  PowerState power_;
  std::int64_t cycle_ = 0;
  long sensor_withheld_ = 0;
  long effector_underruns_ = 0;
  int battery_percent_ = 100;
  double temperature_c_ = 35.0;
  bool paused_ = false;
  JointLog* joint_log_ = nullptr;
  SpeakerWav* speaker_wav_ = nullptr;
};

}  // namespace openr_host
