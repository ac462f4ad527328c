// The hardware-abstraction layer: what the controller sees of a dog, whatever is
// underneath (the ODE-simulated ERS-7 or the real one over Wi-Fi).
//
// Real-time rule: after start(), read_update(), command() and poll_event() allocate
// nothing, take no unbounded lock and throw nothing
// (test/sim/test_sim_body_no_allocation.cpp counts it on the simulated backend).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/ers7.hpp"

namespace klopfdog::hal {

inline constexpr int kSamplesPerUpdate = ers7::kFramesPerUpdate;

// One 8 ms sample of every ERS-7 sensor: SI units where one exists, the robot's raw
// units otherwise.
struct SensorSample {
  std::array<double, ers7::kJointCount> joint_angles_rad{};
  std::array<double, 3> accelerometer_mps2{};  // torso frame: x forward, y left, z up; +9.81 z at rest
  std::array<bool, ers7::kLegCount> paw_contact{};
  int head_touch = 0;  // raw AD, about 0..80
  int back_front_touch = 0;
  int back_middle_touch = 0;
  int back_rear_touch = 0;
  bool chin = false;
  double chest_distance_m = ers7::kChestIrMaxMm / 1000.0;  // chest IR
  double head_near_distance_m = 0.5;                       // nose IR, near range
  double head_far_distance_m = 1.5;                        // nose IR, far range
};

// The touch sensors a person touches, in the order of SensorSample's touch fields.
// Their names are the ones trainer commands, the study and the stimuli use.
enum class TouchSensor : std::uint8_t { kHead = 0, kBackFront, kBackMiddle, kBackRear, kChin, kCount };
inline constexpr int kTouchSensorCount = static_cast<int>(TouchSensor::kCount);
inline constexpr std::array<std::string_view, kTouchSensorCount> kTouchSensorNames{
    "head", "back_front", "back_middle", "back_rear", "chin"};

// Inline, so that code checking trainer commands (bridge/src/validate.cpp, also built
// alone for the fuzzer) needs nothing linked for it.
inline const char* touch_sensor_name(TouchSensor sensor) {
  const auto index = static_cast<std::size_t>(sensor);
  return index < kTouchSensorNames.size() ? kTouchSensorNames[index].data() : "unknown";
}

// False, leaving *sensor alone, for any other name.
inline bool parse_touch_sensor(std::string_view name, TouchSensor* sensor) noexcept {
  for (std::size_t t = 0; t < kTouchSensorNames.size(); ++t) {
    if (name != kTouchSensorNames[t]) continue;
    *sensor = static_cast<TouchSensor>(t);
    return true;
  }
  return false;
}

// One touch sensor's raw reading in `sample`: a pressure sensor's AD value; the chin
// switch 1 when closed, 0 when open.
inline int touch_reading(const SensorSample& sample, TouchSensor sensor) noexcept {
  switch (sensor) {
    case TouchSensor::kHead: return sample.head_touch;
    case TouchSensor::kBackFront: return sample.back_front_touch;
    case TouchSensor::kBackMiddle: return sample.back_middle_touch;
    case TouchSensor::kBackRear: return sample.back_rear_touch;
    case TouchSensor::kChin: return sample.chin ? 1 : 0;
    default: return 0;
  }
}

// Sets it: `raw` is a pressure sensor's AD value; the chin switch closes when raw > 0.
inline void set_touch_reading(SensorSample& sample, TouchSensor sensor, int raw) noexcept {
  switch (sensor) {
    case TouchSensor::kHead: sample.head_touch = raw; break;
    case TouchSensor::kBackFront: sample.back_front_touch = raw; break;
    case TouchSensor::kBackMiddle: sample.back_middle_touch = raw; break;
    case TouchSensor::kBackRear: sample.back_rear_touch = raw; break;
    case TouchSensor::kChin: sample.chin = raw > 0; break;
    default: break;
  }
}

// The ball as the camera's detector saw it in the latest image (vision::BallDetector
// makes it, on the simulated and the real dog alike).
struct BallSighting {
  bool seen = false;
  double x = 0.0;        // centroid, normalised: 0 left .. 1 right
  double y = 0.0;        // 0 top .. 1 bottom
  double area = 0.0;     // blob pixels as a fraction of all the image's pixels
  double pixel_x = 0.0;  // centroid in pixels, (0, 0) the centre of the top-left pixel
  double pixel_y = 0.0;
  int pixel_count = 0;
};

// How the body stands, from the motion module: the stimuli need it (the chest IR
// sees the floor differently in each posture).
enum class Posture : std::uint8_t { kStanding, kWalking, kSitting, kLying, kMoving };

const char* posture_name(Posture posture);

// One sensor update, every 32 ms: the last four frames' samples (oldest first; the
// latest alone where a backend has only that), the ball sighting, the posture and
// the action. docs/glossary.md: frame, sensor update.
struct SensorUpdate {
  std::int64_t utime = 0;         // microseconds on the body's clock
  std::int64_t frame_number = 0;  // the robot's own 8 ms frame counter, of the latest sample
  int sample_count = 0;           // 1..4
  std::array<SensorSample, kSamplesPerUpdate> samples{};
  BallSighting ball;
  Posture posture = Posture::kStanding;
  actions::Action action = actions::kNone;  // the action the body is carrying out
  bool action_finished = true;

  const SensorSample& latest() const {
    return samples[static_cast<std::size_t>(sample_count > 0 ? sample_count - 1 : 0)];
  }
};

enum class Health : std::uint8_t { kUnconfigured, kConfigured, kRunning, kStopped, kFault, kShutDown };

const char* health_name(Health health);

// What a lifecycle transition came to, after ros2_control's return types:
//   kSuccess  the body is in the transition's new state;
//   kFailure  the transition was refused: the body was in the wrong state for it, or
//             its configuration is wrong; nothing changed, and asking again the same
//             way fails again;
//   kError    the body could not carry it out (the system or a library failed, e.g.
//             no thread or no renderer); it let go of what it had taken and stays in
//             the state it was in.
// [[nodiscard]]: a caller that drops a result does not compile, so no failed start
// goes unnoticed.
enum class ResultCode : std::uint8_t { kSuccess, kFailure, kError };

const char* result_code_name(ResultCode code);

struct [[nodiscard]] Result {
  ResultCode code = ResultCode::kSuccess;
  std::string reason;  // empty on success

  bool ok() const noexcept { return code == ResultCode::kSuccess; }
  static Result success() { return {}; }
  static Result failure(std::string why) { return {ResultCode::kFailure, std::move(why)}; }
  static Result error(std::string why) { return {ResultCode::kError, std::move(why)}; }
};

enum class Transition : std::uint8_t { kConfigure, kStart, kStop, kShutdown };

const char* transition_name(Transition transition);

// The one table of which state each transition may start from, for every body:
// configure from unconfigured; start from configured or stopped; stop from running
// or fault (a fault happens while running); shutdown from anything but shut down.
// Success when `now` may start `transition`, a kFailure naming both otherwise.
Result check_transition(Transition transition, Health now);

// The controller's view of a dog. The lifecycle follows OPEN-R's objects:
// configure (DoInit) -> start (DoStart) -> updates -> stop (DoStop) -> shutdown (DoDestroy).
// start() may follow stop() again. The lifecycle is the same for every body, so it is
// here: each transition is checked against check_transition's table, then carried out
// by the backend (on_configure() ...); on success the body is in the new state. Each
// reports its Result and throws nothing.
class Body {
 public:
  // The longest fault reason kept; a longer one is cut there.
  static constexpr std::size_t kFaultCapacity = 127;

  Body();
  virtual ~Body() = default;

  Result configure();  // reserves everything the body runs with
  Result start();
  Result stop();
  Result shutdown();  // stops first when running
  Health health() const noexcept { return health_; }
  const std::string& fault() const noexcept { return fault_; }  // why health() is kFault; empty otherwise

  // The next sensor update (for the simulator: after simulating 32 ms). Returns
  // false, leaving `update` alone, when the body is not running.
  virtual bool read_update(SensorUpdate& update) noexcept = 0;
  // Carried out from the next 8 ms frame on; see klopfdog/robot/actions.hpp.
  virtual void command(actions::Action action) noexcept = 0;
  // Action progress (started, finished, preempted, refused), oldest first.
  virtual bool poll_event(actions::ActionEvent& event) noexcept = 0;

 protected:
  // What each transition does for this body, once the table allows it; the state
  // changes only when it succeeds.
  virtual Result on_configure() = 0;
  virtual Result on_start() = 0;
  virtual Result on_stop() = 0;
  virtual Result on_shutdown() = 0;
  // A fault found while running (the dog fell): health() is kFault until stop(). On the
  // update path, so it allocates nothing: the reason goes into room reserved at construction.
  void set_fault(const char* why) noexcept;

 private:
  Result carry_out(Transition transition, Health after, Result (Body::*how)());

  Health health_ = Health::kUnconfigured;
  std::string fault_;
};

}  // namespace klopfdog::hal
