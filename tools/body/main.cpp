// klopfdog body --backend sim: the simulated dog as a body process (--backend ers7: the
// real dog over Wi-Fi, ers7_backend.hpp). It publishes a
// sensor frame every 32 ms of simulated time, carries out the brain's commands and
// the trainer's, and stops the dog when the brain falls silent (docs/channels.md).
//
// Pacing: fast (as fast as it can, not waiting for the brain), lockstep (each frame
// waits for the brain's ack) or wall (one frame per 32 ms of wall-clock time).
#include <time.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "calibration_file.hpp"
#include "camera_publisher.hpp"
#include "cli.hpp"
#include "ers7_backend.hpp"
#include "klopfdog/bridge/body_loop.hpp"
#include "klopfdog/bridge/convert.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/robot/stimuli.hpp"
#include "klopfdog/sim/sim_body.hpp"

namespace {

using namespace klopfdog;

constexpr const char* kUsage =
    "usage: klopfdog body --backend sim [--pace fast|lockstep|wall] [--seconds S] [--dog NAME] [--lcm-url "
    "URL]\n"
    "                     [--calibration FILE] [--seed N] [--lie] [--no-camera] [--pictures-per-s X]\n"
    "\n"
    "  --pace       fast: run ahead of the wall clock without waiting for the brain;\n"
    "               lockstep: each sensor update waits for the brain's ack (default); wall: one\n"
    "               update per 32 ms of wall-clock time\n"
    "  --seconds S  stop after S seconds of simulated time (default: run until interrupted)\n"
    "  --lie        the dog starts lying down\n"
    "  --pictures-per-s X  the camera on CAMERA_IMAGE for people watching (default 5; 0: none)\n";
std::string usage() { return std::string(kUsage) + body::kErs7Usage; }

struct Options {
  bridge::Pace pace = bridge::Pace::kLockstep;
  double seconds = 0.0;
  std::string dog, lcm_url, calibration;
  hal::Calibration calibration_values;  // read from `calibration` while parsing: a bad file is bad input
  std::uint64_t seed = 1;
  bool lie = false;
  bool camera = true;
  double pictures_per_s = 5.0;  // CAMERA_IMAGE, for people watching; 0: none
  bool ers7 = false;            // the real dog (or the emulator) instead of the simulator
  ers7_link::Ers7BodyConfig robot;
};

bridge::Pace parse_pace(const std::string& text) {
  bridge::Pace pace = bridge::Pace::kLockstep;
  if (!bridge::parse_pace(text, &pace))
    throw cli::UsageError("--pace must be fast, lockstep or wall, not '" + text + "'");
  return pace;
}

Options parse(cli::Arguments& args) {
  Options o;
  const auto backend = args.option("backend", "");
  if (backend != "sim" && backend != "ers7") {
    throw cli::UsageError(backend.empty()
                              ? "give --backend sim or --backend ers7"
                              : "backend '" + backend + "' is not available here (known: sim, ers7)");
  }
  o.ers7 = backend == "ers7";
  if (o.ers7) o.robot = body::parse_ers7_options(args);
  o.pace = parse_pace(args.option("pace", "lockstep"));
  o.seconds = std::stod(args.option("seconds", "0"));
  o.dog = args.option("dog", "");
  o.lcm_url = args.option("lcm-url", "");
  o.calibration = args.option("calibration", "");
  if (!o.calibration.empty()) o.calibration_values = hal::load_calibration(o.calibration);
  o.seed = std::stoull(args.option("seed", "1"));
  o.lie = args.flag("lie");
  o.camera = !args.flag("no-camera");
  o.pictures_per_s = std::stod(args.option("pictures-per-s", "5"));
  if (!(o.pictures_per_s >= 0 && o.pictures_per_s <= 30))
    throw cli::UsageError("--pictures-per-s must be 0..30");
  args.positional();
  if (o.seconds < 0) throw cli::UsageError("--seconds must not be negative");
  return o;
}

// The trainer's hands obey TRAINER_COMMAND.
void obey_trainer(sim::Trainer& hands, const lcmt_trainer_command& command) {
  const sim::Vec3 at{command.ball_position[0], command.ball_position[1], command.ball_position[2]};
  switch (command.kind) {
    case lcmt_trainer_command::KIND_PRESS:
    case lcmt_trainer_command::KIND_RELEASE: {
      hal::TouchSensor sensor;
      if (!hal::parse_touch_sensor(command.sensor, &sensor)) break;  // validation lets only these through
      command.kind == lcmt_trainer_command::KIND_PRESS ? hands.press(sensor) : hands.release(sensor);
      break;
    }
    case lcmt_trainer_command::KIND_HAND_AT_CHEST: hands.hold_hand_at_chest(); break;
    case lcmt_trainer_command::KIND_HAND_AWAY: hands.remove_hand(); break;
    case lcmt_trainer_command::KIND_SHOW_BALL: hands.show_ball_at(at); break;
    case lcmt_trainer_command::KIND_MOVE_BALL: hands.move_ball(at); break;
    case lcmt_trainer_command::KIND_HIDE_BALL: hands.hide_ball(); break;
    default: break;  // validation refuses unknown kinds before they get here
  }
}

// What differs between the simulated and the real dog: its clock for --seconds and the loop's hooks.
struct Backend {
  hal::Body& body;
  std::function<double()> time_s;
  bridge::BodyLoop::Hooks hooks;
  bridge::Pace pace;
  std::function<void(std::int64_t utime)> after_step;  // may be empty
};

int run_loop(const Options& options, Backend& backend, bridge::Transport& transport) {
  const bridge::Channels channels(options.dog);
  bridge::BodyLoop loop(backend.body, transport, channels, options.calibration_values, backend.pace,
                        backend.hooks);
  const auto start = std::chrono::steady_clock::now();
  const double end_s = options.seconds > 0 ? backend.time_s() + options.seconds : 0.0;
  for (long long n = 1; !cli::stop_requested; ++n) {
    if (end_s > 0 && backend.time_s() >= end_s - 1e-9) break;
    loop.step();
    if (backend.after_step) backend.after_step(loop.last_update().utime);
    loop.pace(start, n, &cli::stop_requested);
  }
  loop.publish_heartbeat("shutting down", lcmt_heartbeat::STATE_SHUTTING_DOWN);
  return backend.body.health() == hal::Health::kFault ? cli::kExitFailure : cli::kExitOk;
}

// The body the options name, with what the loop needs of it.
struct Dog {
  std::unique_ptr<sim::SimBody> sim;
  std::unique_ptr<body::Ers7Backend> ers7;
  std::unique_ptr<Backend> backend;
};

// The real dog over its link: the wall's clock, the dog's own 32 ms updates pace the loop.
// `pictures` (may be null) gets the camera's images, stamped with the loop's last update.
Dog real_dog(const Options& options, bridge::Transport& transport, body::CameraPublisher* pictures,
             std::atomic<std::int64_t>& last_utime) {
  Dog dog;
  auto robot = options.robot;
  if (pictures)
    robot.on_camera_image = [pictures, &last_utime](const cv::Mat& bgr) { pictures->offer(last_utime, bgr); };
  dog.ers7 = std::make_unique<body::Ers7Backend>(robot, transport, options.dog);
  body::Ers7Backend* link = dog.ers7.get();
  ers7_link::Ers7Body& ers7_body = link->body();
  const auto started = std::chrono::steady_clock::now();
  bridge::BodyLoop::Hooks hooks;
  hooks.trainer = [link](const lcmt_trainer_command& c) { link->annotate(c); };
  hooks.before_step = [link](std::int64_t utime) { link->publish_link_health(utime); };
  hooks.update_waiting = [&ers7_body] { return ers7_body.frame_waiting(); };  // the fd: once configured
  const auto time_s = [started] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  const auto after_step = [&last_utime](std::int64_t utime) { last_utime = utime; };
  dog.backend.reset(new Backend{ers7_body, time_s, hooks, bridge::Pace::kRobot, after_step});
  return dog;
}

// The simulated dog: its own clock, paced as the options say.
Dog simulated_dog(const Options& options, body::CameraPublisher* pictures) {
  Dog dog;
  sim::SimBodyConfig config;
  config.world.seed = options.seed;
  config.camera = options.camera;
  config.calibration = options.calibration_values;
  if (options.lie) config.initial_motion = motion::kLie;
  dog.sim = std::make_unique<sim::SimBody>(config);
  sim::SimBody& sim = *dog.sim;
  bridge::BodyLoop::Hooks hooks;
  hooks.trainer = [&sim](const lcmt_trainer_command& c) { obey_trainer(sim.trainer(), c); };
  const auto show = [&sim, pictures](std::int64_t utime) {
    if (pictures && pictures->due()) pictures->offer(utime, sim.camera_image());
  };
  dog.backend.reset(
      new Backend{sim, [&sim] { return sim.ground_truth().time_s; }, hooks, options.pace, show});
  return dog;
}

// Builds the body the options name, runs it until stopped and shuts it down.
int run_body(const Options& options) {
  const auto lcm_url = bridge::resolve_lcm_url(options.lcm_url);
  bridge::LcmTransport transport(lcm_url);
  // The camera's pictures for people watching, published off the body's loop.
  std::unique_ptr<body::CameraPublisher> pictures;
  if (options.camera && options.pictures_per_s > 0)
    pictures = std::make_unique<body::CameraPublisher>(lcm_url, options.dog, options.pictures_per_s);
  std::atomic<std::int64_t> last_utime{0};  // the loop's, for the robot link's pictures
  Dog dog = options.ers7 ? real_dog(options, transport, pictures.get(), last_utime)
                         : simulated_dog(options, pictures.get());
  hal::Body& body = dog.backend->body;
  // Whatever the job throws is a failure at run time: the reason on stderr, exit 1.
  for (auto transition : {&hal::Body::configure, &hal::Body::start}) {
    if (const hal::Result result = (body.*transition)(); !result.ok())
      throw std::runtime_error("the body did not start: " + result.reason);
  }
  if (dog.ers7)
    dog.backend->hooks.update_fd = dog.ers7->body().frame_fd();  // -1 until the body is configured
  cli::stop_on_signals();
  const int code = run_loop(options, *dog.backend, transport);
  if (const hal::Result result = body.shutdown(); !result.ok())
    throw std::runtime_error("the body did not shut down: " + result.reason);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog body", usage(), argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = parse(args);
    return [options] { return run_body(options); };
  });
}
