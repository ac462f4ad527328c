#include "klopfdog/sim/sim_body.hpp"
#include "klopfdog/sim/nose_camera_scene.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "klopfdog/robot/vision.hpp"
#include "klopfdog/sim/camera.hpp"

namespace klopfdog::sim {

struct SimBody::Parts {
  Parts(const SimBodyConfig& config, const DogWorldConfig& world_config)
      : motion(config.initial_motion),
        executor(motion, config.timing),
        world(world_config),
        detector(config.calibration.ball.colour) {}
  motion::MotionGenerator motion;
  actions::ActionExecutor executor;
  DogWorld world;
  std::unique_ptr<CameraRenderer> camera;
  vision::BallDetector detector;
  CameraScene scene;
  int renders = 0;
  int skipped_renders = 0;
  int repeated_views = 0;
  CostSplit costs;
  // The view of the last camera frame: the same view again gives the same sighting.
  bool seen_any = false;
  CameraPose seen_camera;
  SceneBall seen_ball;
  std::size_t seen_boxes = 0;
  double seen_light = 1.0;
};

namespace {

std::int64_t now_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool same_point(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// Exactly the camera, ball and room of the picture before. The room's boxes are walls,
// which never move once placed, so their count tells whether the room changed.
bool same_view(const CameraScene& scene, const CameraPose& camera, const SceneBall& ball, std::size_t boxes,
               double light) {
  return same_point(scene.camera.position, camera.position) &&
         same_point(scene.camera.forward, camera.forward) && same_point(scene.camera.up, camera.up) &&
         same_point(scene.ball.centre, ball.centre) && scene.ball.visible == ball.visible &&
         scene.boxes.size() == boxes && scene.light_level == light;
}

// The pose the dog is placed in: the motion module's own first frame, so that the
// physics starts where the motion does.
JointAngles first_pose(motion::Motion initial) {
  motion::MotionGenerator generator(initial);
  JointAngles joints{};
  generator.next_frame(joints.data());
  return joints;
}

}  // namespace

SimBody::SimBody(const SimBodyConfig& config) : config_(config) {}
SimBody::~SimBody() = default;

hal::Result SimBody::on_configure() {
  if (config_.camera_fps < 1 || config_.camera_fps > 240)
    return hal::Result::failure("camera_fps must be 1..240, not " + std::to_string(config_.camera_fps));
  DogWorldConfig world_config = config_.world;
  world_config.initial_joints = first_pose(config_.initial_motion);
  try {
    parts_ = std::make_unique<Parts>(config_, world_config);
    if (config_.camera) parts_->camera = std::make_unique<CameraRenderer>();
    parts_->scene.boxes.reserve(64);
  } catch (const std::exception& e) {
    parts_.reset();
    return hal::Result::error(std::string("cannot build the simulated dog: ") + e.what());
  }
  parts_->executor.set_block(actions::kNotRunning);
  next_camera_time_s_ = parts_->world.time_s();
  return hal::Result::success();
}

hal::Result SimBody::on_start() {
  parts_->executor.set_block(actions::kNotBlocked);
  return hal::Result::success();
}

hal::Result SimBody::on_stop() {
  parts_->executor.set_block(actions::kNotRunning);
  return hal::Result::success();
}

hal::Result SimBody::on_shutdown() {
  parts_.reset();
  return hal::Result::success();
}

Trainer& SimBody::trainer() { return world().trainer(); }

DogWorld& SimBody::world() {
  if (!parts_) throw std::logic_error("the simulated body is not configured");
  return parts_->world;
}

const cv::Mat& SimBody::camera_image() {
  if (!parts_ || !parts_->camera) {
    static const cv::Mat empty;
    return empty;
  }
  fill_nose_camera_scene(parts_->world, parts_->scene);
  return parts_->camera->render(parts_->scene);
}

GroundTruth SimBody::ground_truth() const {
  GroundTruth truth;
  if (!parts_) return truth;
  const WorldSample& s = parts_->world.sensors();
  truth.torso = s.torso;
  truth.ball_position = s.ball_position;
  truth.ball_visible = s.ball_visible;
  truth.time_s = s.time_s;
  truth.renders = parts_->renders;
  truth.skipped_renders = parts_->skipped_renders;
  truth.repeated_views = parts_->repeated_views;
  return truth;
}

CostSplit SimBody::costs() const {
  if (!parts_) return {};
  CostSplit split = parts_->costs;
  split.frames = parts_->world.sensors().frame_number;
  split.resting_frames = parts_->world.resting_frames();
  return split;
}

hal::Posture SimBody::posture() const noexcept {
  const motion::MotionGenerator& m = parts_->motion;
  if (m.walking()) return hal::Posture::kWalking;
  if (!m.settled()) return hal::Posture::kMoving;
  switch (m.last_key_pose()) {
    case motion::kPoseSit: return hal::Posture::kSitting;
    case motion::kPoseLie: return hal::Posture::kLying;
    case motion::kPoseStand: return hal::Posture::kStanding;
    default: return hal::Posture::kMoving;
  }
}

void SimBody::step_frame(hal::SensorSample& sample) noexcept {
  double targets[ers7::kJointCount];
  parts_->executor.next_frame(targets);
  parts_->world.set_joint_targets(targets);
  const std::int64_t start = now_ns();
  parts_->world.step_frame();
  parts_->costs.physics_ns += now_ns() - start;
  sample = parts_->world.sensors().reading;
}

// The camera runs at its own rate; between its frames the last sighting holds.
void SimBody::update_camera(hal::SensorUpdate& frame) noexcept {
  const double now = parts_->world.time_s();
  if (!parts_->camera || now + 1e-9 < next_camera_time_s_) {
    frame.ball = last_ball_;
    return;
  }
  while (next_camera_time_s_ <= now + 1e-9) next_camera_time_s_ += 1.0 / config_.camera_fps;
  Parts& p = *parts_;
  fill_nose_camera_scene(p.world, p.scene);
  // A dog at rest with the ball held still sees the same picture every frame: rendering
  // and searching it again would give the same sighting, bit for bit.
  if (p.seen_any && same_view(p.scene, p.seen_camera, p.seen_ball, p.seen_boxes, p.seen_light)) {
    ++p.repeated_views;
    frame.ball = last_ball_;
    return;
  }
  p.seen_any = true;
  p.seen_camera = p.scene.camera;
  p.seen_ball = p.scene.ball;
  p.seen_boxes = p.scene.boxes.size();
  p.seen_light = p.scene.light_level;
  hal::BallSighting sighting;
  // Only the pixels the ball can cover are rendered and searched: the answer is the
  // full frame's (test/vision: BallRegion), at a fraction of the cost.
  if (const auto region = ball_image_region(p.scene)) {
    const std::int64_t start = now_ns();
    const cv::Mat& picture = p.camera->render_region(p.scene, *region);
    const std::int64_t rendered = now_ns();
    sighting = p.detector.detect(picture, *region);
    p.costs.render_ns += rendered - start;
    p.costs.detect_ns += now_ns() - rendered;
    ++p.renders;
  } else {
    ++p.skipped_renders;
  }
  last_ball_ = sighting;
  frame.ball = sighting;
}

void SimBody::check_fall() noexcept {
  const Rotation& r = parts_->world.sensors().torso.rotation;
  const double up_z = r[8];  // the torso's z axis, world z component
  const bool fallen = up_z < config_.fall_tilt_cos;
  if (fallen && parts_->executor.block() == actions::kNotBlocked) {
    parts_->executor.set_block(actions::kFallen);
    set_fault("the dog has fallen over");
  }
}

bool SimBody::read_update(hal::SensorUpdate& frame) noexcept {
  if (health() != hal::Health::kRunning && health() != hal::Health::kFault) return false;
  for (int k = 0; k < hal::kSamplesPerUpdate; ++k) step_frame(frame.samples[static_cast<std::size_t>(k)]);
  frame.sample_count = hal::kSamplesPerUpdate;
  const WorldSample& s = parts_->world.sensors();
  frame.utime = static_cast<std::int64_t>(std::llround(s.time_s * 1e6));
  frame.frame_number = s.frame_number;
  update_camera(frame);
  check_fall();
  frame.posture = posture();
  frame.action = parts_->executor.current();
  frame.action_finished = parts_->executor.finished();
  return true;
}

void SimBody::command(actions::Action action) noexcept {
  if (parts_) parts_->executor.command(action);
}

bool SimBody::poll_event(actions::ActionEvent& event) noexcept {
  return parts_ && parts_->executor.pop_event(&event);
}

}  // namespace klopfdog::sim
