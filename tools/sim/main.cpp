// klopfdog sim: runs the simulated dog headless for a while, carrying out a
// timed action sequence, and can save what its camera saw and a third-person view
// as PNG files for people to look at.
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration_file.hpp"
#include "cli.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/robot/stimuli.hpp"
#include "klopfdog/sim/camera.hpp"
#include "klopfdog/sim/sim_body.hpp"
#include "klopfdog/sim/views.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog sim [--seconds S] [--actions T:ACTION,...] [--ball AHEAD_M[,LEFT_M[,HEIGHT_M]]] "
    "[--lie]\n"
    "                    [--seed N] [--calibration FILE] [--png-dir DIR] [--png-every S]\n"
    "  Simulates the dog for S seconds (default 10). --actions gives timed commands, e.g.\n"
    "  0:forward,4:sit,7:stand (actions: forward, backward, sit, stand, stop, none), each held\n"
    "  until the next. --ball shows the\n"
    "  pink ball in front of the dog. Prints a trajectory line every 0.5 s; --png-dir saves the\n"
    "  camera image and a third-person view every --png-every seconds (default 1).\n";

struct TimedAction {
  double at_s;
  actions::Action action;
};

std::vector<TimedAction> parse_actions(const std::string& text) {
  std::vector<TimedAction> plan;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto colon = item.find(':');
    actions::Action action;
    if (colon == std::string::npos || !actions::parse_action(item.substr(colon + 1).c_str(), &action)) {
      throw cli::UsageError("--actions: '" + item + "' is not TIME:ACTION");
    }
    plan.push_back({std::stod(item.substr(0, colon)), action});
  }
  return plan;
}

void save_pictures(const std::string& dir, double t, sim::SimBody& body, sim::CameraRenderer& outside) {
  char name[64];
  std::snprintf(name, sizeof name, "%07.3f", t);
  const auto& camera = body.camera_image();
  if (!camera.empty()) cv::imwrite(dir + "/camera-" + name + ".png", camera);
  cv::imwrite(dir + "/view-" + name + ".png", outside.render(sim::third_person_scene(body)));
}

// What one run of the simulated dog is to do, read from the arguments.
struct Run {
  double seconds = 10.0;
  std::vector<TimedAction> plan;
  std::vector<double> ball;  // ahead, left, height in m; empty: no ball
  sim::SimBodyConfig config;
  std::string png_dir;
  double png_every = 1.0;
};

Run read_run(cli::Arguments& args) {
  Run run;
  run.seconds = std::stod(args.option("seconds", "10"));
  run.plan = parse_actions(args.option("actions", ""));
  const auto ball = args.option("ball", "");
  const bool lie = args.flag("lie");
  run.config.world.seed = std::stoull(args.option("seed", "1"));
  const auto calibration = args.option("calibration", "");
  run.png_dir = args.option("png-dir", "");
  run.png_every = std::stod(args.option("png-every", "1"));
  args.positional();
  if (!(run.seconds > 0 && run.seconds <= 86400)) throw cli::UsageError("--seconds must be from 0 to 86400");
  if (lie) run.config.initial_motion = motion::kLie;
  if (!calibration.empty()) run.config.calibration = hal::load_calibration(calibration);
  if (!ball.empty()) {
    std::stringstream parts(ball);
    for (std::string part; std::getline(parts, part, ',');) run.ball.push_back(std::stod(part));
    run.ball.resize(3, 0.0);
    if (run.ball[2] <= 0.0) run.ball[2] = 0.2;  // held up in front of the dog's face, where its camera looks
  }
  return run;
}

// Carries out the plan, printing the trajectory and saving the pictures.
int simulate(const Run& run) {
  sim::SimBody body(run.config);
  // Whatever the job throws is a failure at run time: the reason on stderr, exit 1.
  hal::Result result = body.configure();
  if (result.ok()) result = body.start();
  if (!result.ok()) throw std::runtime_error("the simulated dog did not start: " + result.reason);
  if (!run.ball.empty()) body.trainer().show_ball_in_front(run.ball[0], run.ball[1], run.ball[2]);
  std::unique_ptr<sim::CameraRenderer> outside;
  if (!run.png_dir.empty()) {
    std::filesystem::create_directories(run.png_dir);
    outside = std::make_unique<sim::CameraRenderer>(cv::Size{416, 320});
  }
  hal::StimulusDeriver deriver(run.config.calibration);
  hal::SensorUpdate frame;
  std::size_t next_action = 0;
  actions::Action current = actions::kNone;
  double next_print = 0.0, next_png = 0.0;
  std::puts("t_s,x_m,y_m,z_m,posture,action,ball_seen");
  const double start = body.ground_truth().time_s;
  for (double t = 0.0; t < run.seconds; t = body.ground_truth().time_s - start) {
    // Like a brain that keeps selecting it, each planned action is commanded at every
    // update until the next one is due.
    while (next_action < run.plan.size() && run.plan[next_action].at_s <= t)
      current = run.plan[next_action++].action;
    body.command(current);
    body.read_update(frame);
    deriver.derive(frame);
    if (t + 1e-9 >= next_print) {
      const auto p = body.ground_truth().torso.position;
      std::printf("%.3f,%.4f,%.4f,%.4f,%s,%s,%d\n", t, p.x, p.y, p.z, hal::posture_name(frame.posture),
                  actions::action_name(frame.action), frame.ball.seen ? 1 : 0);
      next_print += 0.5;
    }
    if (outside && t + 1e-9 >= next_png) {
      save_pictures(run.png_dir, t, body, *outside);
      next_png += run.png_every;
    }
  }
  if (body.health() == hal::Health::kFault) throw std::runtime_error(body.fault());
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::run_command("klopfdog sim", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto run = read_run(args);
    return [run] { return simulate(run); };
  });
}
