// The simulated ERS-7 behind the HAL: the ODE dog, the motion module, the action
// semantics, the nose camera and the ball detector, stepped in the robot's own
// rhythm (four 8 ms frames per 32 ms sensor update).
//
// Real-time rule: after start(), read_update(), command() and poll_event() allocate
// nothing (test/sim/test_sim_body_no_allocation.cpp names the one library call that
// still may, and why).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/calibration.hpp"
#include "klopfdog/robot/hal.hpp"
#include "klopfdog/robot/motion.hpp"
#include "klopfdog/sim/dog_world.hpp"

namespace klopfdog::sim {

struct SimBodyConfig {
  DogWorldConfig world;
  hal::Calibration calibration;
  motion::Motion initial_motion = motion::kStand;  // kLie starts the dog lying down
  actions::ActionTiming timing = actions::default_timing();
  bool camera = true;  // render and detect at camera_fps; false: the ball is never seen
  int camera_fps = ers7::kCameraFps;
  double fall_tilt_cos = 0.5;  // fallen when the torso's up axis is more than 60 degrees from vertical
};

// What the simulator knows that a real robot would not: for tests, judges and pictures.
struct GroundTruth {
  BodyState torso;
  Vec3 ball_position;
  bool ball_visible = false;
  double time_s = 0.0;
  int renders = 0;          // camera frames rendered so far
  int skipped_renders = 0;  // camera frames skipped because the ball could not be in view
  int repeated_views = 0;   // camera frames that saw exactly the view before: its sighting holds
};

// Where the body's time went since configure(), on the steady clock: for benchmarks
// (test/bench/bench_study_throughput.cpp). Read on every update, it costs two clock
// reads per 8 ms frame and two per camera frame.
struct CostSplit {
  std::int64_t physics_ns = 0;  // the world's frames, at rest or not
  std::int64_t render_ns = 0;   // the nose camera's pictures
  std::int64_t detect_ns = 0;   // the ball detector on them
  std::int64_t frames = 0;
  std::int64_t resting_frames = 0;  // frames the world spent at rest (not integrated)
};

class SimBody final : public hal::Body {
 public:
  explicit SimBody(const SimBodyConfig& config);
  ~SimBody() override;

  bool read_update(hal::SensorUpdate& frame) noexcept override;
  void command(actions::Action action) noexcept override;
  bool poll_event(actions::ActionEvent& event) noexcept override;

  // The person's hands (sim only). Valid after configure().
  Trainer& trainer();
  DogWorld& world();
  GroundTruth ground_truth() const;
  CostSplit costs() const;
  // What the nose camera sees now (BGR, 208 x 160), rendered on request for people
  // to look at; empty when the camera is off.
  const cv::Mat& camera_image();

 protected:
  hal::Result on_configure() override;
  hal::Result on_start() override;
  hal::Result on_stop() override;
  hal::Result on_shutdown() override;

 private:
  struct Parts;
  void step_frame(hal::SensorSample& sample) noexcept;
  void update_camera(hal::SensorUpdate& frame) noexcept;
  hal::Posture posture() const noexcept;
  void check_fall() noexcept;

  SimBodyConfig config_;
  std::unique_ptr<Parts> parts_;
  double next_camera_time_s_ = 0.0;
  hal::BallSighting last_ball_;
};

}  // namespace klopfdog::sim
