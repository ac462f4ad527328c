// klopfdog sim: runs the simulated dog headless for a while, carrying out a
// timed action sequence, and can save what its camera saw and a third-person view
// as PNG files for people to look at.
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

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

}  // namespace

int main(int argc, char** argv) {
  cli::Arguments args(argc, argv);
  try {
    if (args.flag("help")) {
      std::fputs(kUsage, stdout);
      return cli::kExitOk;
    }
    const double seconds = std::stod(args.option("seconds", "10"));
    const auto plan = parse_actions(args.option("actions", ""));
    const auto ball = args.option("ball", "");
    const bool lie = args.flag("lie");
    const auto seed = std::stoull(args.option("seed", "1"));
    const auto calibration = args.option("calibration", "");
    const auto png_dir = args.option("png-dir", "");
    const double png_every = std::stod(args.option("png-every", "1"));
    args.positional();
    if (!(seconds > 0 && seconds <= 86400)) throw cli::UsageError("--seconds must be from 0 to 86400");

    sim::SimBodyConfig config;
    config.world.seed = seed;
    if (lie) config.initial_motion = motion::kLie;
    if (!calibration.empty()) config.calibration = hal::load_calibration(calibration);
    sim::SimBody body(config);
    body.configure();
    body.start();
    if (!ball.empty()) {
      std::vector<double> where;
      std::stringstream parts(ball);
      for (std::string part; std::getline(parts, part, ',');) where.push_back(std::stod(part));
      where.resize(3, 0.0);
      if (where[2] <= 0.0) where[2] = 0.2;  // held up in front of the dog's face, where its camera looks
      body.trainer().show_ball_in_front(where[0], where[1], where[2]);
    }
    std::unique_ptr<sim::CameraRenderer> outside;
    if (!png_dir.empty()) {
      std::filesystem::create_directories(png_dir);
      outside = std::make_unique<sim::CameraRenderer>(cv::Size{416, 320});
    }
    hal::StimulusDeriver deriver(config.calibration);
    hal::SensorFrame frame;
    std::size_t next_action = 0;
    actions::Action current = actions::kNone;
    double next_print = 0.0, next_png = 0.0;
    std::puts("t_s,x_m,y_m,z_m,posture,action,ball_seen");
    const double start = body.ground_truth().time_s;
    for (double t = 0.0; t < seconds; t = body.ground_truth().time_s - start) {
      // Like a brain that keeps selecting it, each planned action is commanded at every
      // update until the next one is due.
      while (next_action < plan.size() && plan[next_action].at_s <= t) current = plan[next_action++].action;
      body.command(current);
      body.read_frame(frame);
      deriver.derive(frame);
      if (t + 1e-9 >= next_print) {
        const auto p = body.ground_truth().torso.position;
        std::printf("%.3f,%.4f,%.4f,%.4f,%s,%s,%d\n", t, p.x, p.y, p.z, hal::posture_name(frame.posture),
                    actions::action_name(frame.action), frame.ball.seen ? 1 : 0);
        next_print += 0.5;
      }
      if (outside && t + 1e-9 >= next_png) {
        save_pictures(png_dir, t, body, *outside);
        next_png += png_every;
      }
    }
    if (body.health() == hal::Health::kFault) {
      std::fprintf(stderr, "klopfdog sim: %s\n", body.fault().c_str());
      return cli::kExitFailure;
    }
    return cli::kExitOk;
  } catch (const cli::UsageError& error) {
    std::fprintf(stderr, "klopfdog sim: %s\n%s", error.what(), kUsage);
  } catch (const core::ConfigError& error) {
    std::fprintf(stderr, "klopfdog sim: %s\n", error.what());
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "klopfdog sim: a number was expected (%s)\n%s", error.what(), kUsage);
  }
  return cli::kExitBadInput;
}
