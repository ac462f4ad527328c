// klopfdog body --backend sim: the simulated dog as a body process (--backend ers7: the
// real dog over Wi-Fi, ers7_backend.hpp). It publishes a
// sensor frame every 32 ms of simulated time, carries out the brain's commands and
// the trainer's, and stops the dog when the brain falls silent (docs/channels.md).
//
// Pacing: fast (as fast as it can, not waiting for the brain), lockstep (each frame
// waits for the brain's ack) or wall (one frame per 32 ms of wall-clock time).
#include <time.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "cli.hpp"
#include "ers7_backend.hpp"
#include "klopfdog/bridge/body_link.hpp"
#include "klopfdog/bridge/convert.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/robot/stimuli.hpp"
#include "klopfdog/sim/sim_body.hpp"

namespace {

using namespace klopfdog;
using Clock = std::chrono::steady_clock;

constexpr const char* kUsage =
    "usage: klopfdog body --backend sim [--pace fast|lockstep|wall] [--seconds S] [--dog NAME] [--lcm-url "
    "URL]\n"
    "                     [--calibration FILE] [--seed N] [--lie] [--no-camera]\n"
    "\n"
    "  --pace       fast: run ahead of the wall clock without waiting for the brain;\n"
    "               lockstep: each frame waits for the brain's ack (default); wall: 32 ms a frame\n"
    "  --seconds S  stop after S seconds of simulated time (default: run until interrupted)\n"
    "  --lie        the dog starts lying down\n";
std::string usage() { return std::string(kUsage) + body::kErs7Usage; }

constexpr auto kHeartbeatEvery = std::chrono::milliseconds(100);
constexpr auto kLockstepWait = std::chrono::milliseconds(100);

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

enum class Pace { kFast, kLockstep, kWall };

struct Options {
  Pace pace = Pace::kLockstep;
  double seconds = 0.0;
  std::string dog, lcm_url, calibration;
  hal::Calibration calibration_values;  // read from `calibration` while parsing: a bad file is bad input
  std::uint64_t seed = 1;
  bool lie = false;
  bool camera = true;
  bool ers7 = false;  // the real dog (or the emulator) instead of the simulator
  ers7_link::Ers7BodyConfig robot;
};

Pace parse_pace(const std::string& text) {
  if (text == "fast") return Pace::kFast;
  if (text == "lockstep") return Pace::kLockstep;
  if (text == "wall") return Pace::kWall;
  throw cli::UsageError("--pace must be fast, lockstep or wall, not '" + text + "'");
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
      sim::TouchSensor sensor;
      if (!sim::parse_touch_sensor(command.sensor, &sensor)) break;  // validation lets only these through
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

std::int8_t heartbeat_state(hal::Health health) {
  switch (health) {
    case hal::Health::kRunning: return lcmt_heartbeat::STATE_RUNNING;
    case hal::Health::kStopped: return lcmt_heartbeat::STATE_STOPPED;
    case hal::Health::kFault: return lcmt_heartbeat::STATE_FAULT;
    case hal::Health::kShutDown: return lcmt_heartbeat::STATE_SHUTTING_DOWN;
    default: return lcmt_heartbeat::STATE_STARTING;
  }
}

// What differs between the simulated and the real dog.
struct Backend {
  hal::Body& body;
  std::function<void(const lcmt_trainer_command&)> trainer;
  std::function<double()> time_s;     // the body's clock, for --seconds
  body::Ers7Backend* ers7 = nullptr;  // the real dog: paced by its frames, with link health
};

class BodyProcess {
 public:
  BodyProcess(const Options& options, const Backend& backend, bridge::Transport& transport)
      : options_(options),
        backend_(backend),
        body_(backend.body),
        channels_(options.dog),
        deriver_(calibration(options)),
        link_(transport, channels_,
              {[this](const lcmt_action_command& c) { on_command(c); },
               [this](const lcmt_trainer_command& c) { backend_.trainer(c); }}) {}

  static hal::Calibration calibration(const Options& options) { return options.calibration_values; }

  int run() {
    const auto start = Clock::now();
    next_heartbeat_ = start;
    const double end_s = options_.seconds > 0 ? backend_.time_s() + options_.seconds : 0.0;
    for (long long n = 1; !stop_requested; ++n) {
      if (end_s > 0 && backend_.time_s() >= end_s - 1e-9) break;
      step_once();
      pace(start, n);
    }
    publish_heartbeat("shutting down", lcmt_heartbeat::STATE_SHUTTING_DOWN);
    return body_.health() == hal::Health::kFault ? cli::kExitFailure : cli::kExitOk;
  }

 private:
  void on_command(const lcmt_action_command& command) {
    if (!watchdog_tripped_) body_.command(bridge::action_of(command));
  }

  void step_once() {
    watch_the_brain();
    if (backend_.ers7) backend_.ers7->publish_link_health(frame_.utime);
    if (!body_.read_frame(frame_)) {  // the real dog's link is down: the brain just waits
      if (Clock::now() >= next_heartbeat_) publish_heartbeat(watchdog_tripped_ ? "brain silent" : "");
      return;
    }
    const hal::Stimuli& stimuli = deriver_.derive(frame_);
    link_.publish_frame(frame_, stimuli);
    actions::ActionEvent event;
    while (body_.poll_event(event)) link_.publish_event(event, frame_.utime);
    if (Clock::now() >= next_heartbeat_) publish_heartbeat(watchdog_tripped_ ? "brain silent" : "");
  }

  // 500 ms of wall-clock silence from the brain stops the dog, in every pacing mode.
  void watch_the_brain() {
    const bool silent = link_.brain_silent();
    if (silent && !watchdog_tripped_) {
      watchdog_tripped_ = true;
      body_.command(actions::kStop);
      publish_heartbeat("brain silent for 500 ms: the dog is stopped");
    } else if (!silent && watchdog_tripped_) {
      watchdog_tripped_ = false;
      publish_heartbeat("brain heard again");
    }
  }

  void pace(Clock::time_point start, long long frames) {
    if (backend_.ers7) {  // the dog's own 32 ms clock paces it
      // One wait for both: the brain's messages and the dog's next frame, whichever comes
      // first (polling for the frame would add up to a poll's period to every round trip).
      ers7_link::Ers7Body& dog = backend_.ers7->body();
      const auto deadline = Clock::now() + std::chrono::milliseconds(40);
      for (auto now = Clock::now(); !stop_requested && !dog.frame_waiting() && now < deadline;
           now = Clock::now()) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
        link_.handle(static_cast<int>(left), dog.frame_fd());
      }
      return;
    }
    switch (options_.pace) {
      case Pace::kFast: link_.handle(0); break;
      case Pace::kLockstep:
        // A silent brain must not freeze the body: keep simulating (at about the
        // wall clock) so that the watchdog can act and a restarted brain can join.
        if (!link_.wait_for_ack(kLockstepWait)) wait_until(start + frames * std::chrono::milliseconds(32));
        break;
      case Pace::kWall: wait_until(start + frames * std::chrono::milliseconds(ers7::kSensorUpdateMs)); break;
    }
  }

  void wait_until(Clock::time_point deadline) {
    for (auto now = Clock::now(); now < deadline && !stop_requested; now = Clock::now()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
      link_.handle(static_cast<int>(std::max<long long>(left, 0)));
    }
  }

  void publish_heartbeat(const char* text, std::int8_t state = -1) {
    const std::int8_t watchdog =
        watchdog_tripped_ ? lcmt_heartbeat::WATCHDOG_TRIPPED : lcmt_heartbeat::WATCHDOG_OK;
    link_.publish_heartbeat(frame_.utime, state >= 0 ? state : heartbeat_state(body_.health()), watchdog,
                            text);
    next_heartbeat_ = Clock::now() + kHeartbeatEvery;
  }

  const Options& options_;
  Backend backend_;
  hal::Body& body_;
  bridge::Channels channels_;
  hal::StimulusDeriver deriver_;
  bridge::BodyLink link_;
  hal::SensorFrame frame_;
  bool watchdog_tripped_ = false;
  Clock::time_point next_heartbeat_;
};

// Builds the body the options name, runs it until stopped and shuts it down.
int run_body(const Options& options) {
  bridge::Transport transport(bridge::resolve_lcm_url(options.lcm_url));
  std::unique_ptr<sim::SimBody> sim_body;
  std::unique_ptr<body::Ers7Backend> ers7;
  std::unique_ptr<Backend> backend;
  if (options.ers7) {
    ers7 = std::make_unique<body::Ers7Backend>(options.robot, transport, options.dog);
    const auto started = Clock::now();
    backend.reset(new Backend{
        ers7->body(), [&](const lcmt_trainer_command& c) { ers7->annotate(c); },
        [started] { return std::chrono::duration<double>(Clock::now() - started).count(); }, ers7.get()});
  } else {
    sim::SimBodyConfig config;
    config.world.seed = options.seed;
    config.camera = options.camera;
    config.calibration = options.calibration_values;
    if (options.lie) config.initial_motion = motion::kLie;
    sim_body = std::make_unique<sim::SimBody>(config);
    sim::SimBody& sim = *sim_body;
    backend.reset(new Backend{sim, [&sim](const lcmt_trainer_command& c) { obey_trainer(sim.trainer(), c); },
                              [&sim] { return sim.ground_truth().time_s; }});
  }
  hal::Body& body = backend->body;
  body.configure();
  body.start();
  BodyProcess process(options, *backend, transport);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const int code = process.run();
  body.shutdown();
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog body", usage(), argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = parse(args);
    return [options] { return run_body(options); };
  });
}
