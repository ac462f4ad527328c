// klopfdog teach: a person trains the simulated dog from the keyboard, in a
// terminal. Keys toggle the dog's sensors and the ball (a terminal reports no key
// releases, so every key presses or lets go); the screen shows the nose camera,
// a third-person view, the current action and the live weights. The session runs
// at real time (or --speed X) and can be kept as a brain trace (--trace) and an
// LCM log (--log).
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "cli.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/sim/camera.hpp"
#include "klopfdog/study/in_process_study.hpp"
#include "klopfdog/study/session_log.hpp"
#include "klopfdog/study/sim_arena.hpp"
#include "klopfdog/study/trace.hpp"
#include "terminal.hpp"
#include "terminal_view.hpp"

namespace {

using namespace klopfdog;

const char* kUsage =
    "usage: klopfdog teach [--config BRAIN.yaml] [--seed N] [--speed X] [--seconds S] [--ascii]\n"
    "                      [--trace TRACE.csv] [--log SESSION.lcmlog] [--study --subject ID]\n"
    "  Train the simulated dog from the keyboard. Keys (each presses or lets go):\n"
    "    h head   1 back front   2 back middle   3 back rear   c chin\n"
    "    x hand at the chest   b pink ball in front of the dog   space: let go of everything\n"
    "    q quit\n"
    "  --speed: simulated seconds per real second (default 1). --seconds: stop after S simulated\n"
    "  seconds. --ascii: characters instead of colours. --trace: the brain's state per step as CSV\n"
    "  (klopfdog plot-brain draws it). --log: the session as an LCM log (docs/study.md).\n"
    "  --study (with --log): the experimenter's keys, marking trials in the log for klopfdog study-report:\n"
    "    N / U  natural / unnatural behaviour set (installed at once)\n"
    "    F S B  start finding the US of forward / sit / backward (that behaviour alone; ends when it "
    "appears)\n"
    "    T      start training with the set;  E  end the trial, done;  X  end it, failed\n";

// What the person's hands hold now; each key flips one.
struct Hands {
  bool touch[hal::kTouchSensorCount] = {};
  bool chest = false;
  bool ball = false;
};

bool apply_key(int key, Hands& hands, study::Arena& arena) {
  const auto flip_touch = [&](hal::TouchSensor t) {
    auto& on = hands.touch[static_cast<int>(t)];
    on = !on;
    on ? arena.press(t) : arena.release(t);
  };
  switch (key) {
    case 'h': flip_touch(hal::TouchSensor::kHead); break;
    case '1': flip_touch(hal::TouchSensor::kBackFront); break;
    case '2': flip_touch(hal::TouchSensor::kBackMiddle); break;
    case '3': flip_touch(hal::TouchSensor::kBackRear); break;
    case 'c': flip_touch(hal::TouchSensor::kChin); break;
    case 'x':
      hands.chest = !hands.chest;
      hands.chest ? arena.hold_hand_at_chest() : arena.remove_hand();
      break;
    case 'b':
      hands.ball = !hands.ball;
      hands.ball ? arena.show_ball({0.45, 0.0, 0.13, true}) : arena.hide_ball();
      break;
    case ' ':
      hands = Hands{};
      arena.release_hands();
      break;
    default: return false;
  }
  return true;
}

std::string held(const Hands& hands) {
  std::string text;
  const char* names[] = {"head", "back_front", "back_middle", "back_rear", "chin"};
  for (int t = 0; t < hal::kTouchSensorCount; ++t) {
    if (hands.touch[t]) text += std::string(names[t]) + " ";
  }
  if (hands.chest) text += "hand_at_chest ";
  if (hands.ball) text += "ball ";
  return text.empty() ? "nothing" : text;
}

// What a teaching session is made of: the simulated dog with its brain, and the
// optional LCM log and brain trace wrapped around it (the log innermost, so the
// trace shows what the logged brain saw).
struct Options {
  std::string config_path, trace_path, log_path;
  std::uint64_t seed = 1;
  double speed = 1.0, seconds = 0.0;
  bool ascii = false, study = false;
  int subject = 0;
};

class Session {
 public:
  explicit Session(const Options& o)
      : brain_(core::load_brain_config(o.config_path)), sim_(study::SimArenaConfig{brain_, o.seed, true}) {
    if (!o.log_path.empty()) {
      log_ = std::make_unique<study::SessionLog>(o.log_path, sim_, "");
      top_ = log_.get();
    }
    if (!o.trace_path.empty()) {
      trace_file_ = std::make_unique<std::ofstream>(o.trace_path);
      trace_ = std::make_unique<study::BrainTrace>(*trace_file_);
      traced_ = std::make_unique<study::TracedArena>(*top_, *trace_);
      top_ = traced_.get();
    }
    if (o.study)
      experimenter_ = std::make_unique<study::InProcessStudy>(
          *log_, o.subject, std::string(KLOPFDOG_CONFIG_DIR) + "/study-sets.yaml", KLOPFDOG_VERSION);
  }

  // Runs at `speed` times real time until 'q' or `seconds` of simulated time.
  void run(const Options& o) {
    tools::TerminalView view(o.ascii);
    cli::RawTerminal terminal(true);
    const auto wall_start = std::chrono::steady_clock::now();
    int updates = 0;
    for (bool running = true; running;) {
      running = read_keys();
      const auto& now = top_->advance();
      if (experimenter_) experimenter_->watch(now);
      if (++updates % 3 == 0) view.draw(sim_, held(hands_), last_key_, study_line());
      if (o.seconds > 0 && now.time_s >= o.seconds) running = false;
      std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(now.time_s / o.speed));
    }
    view.draw(sim_, held(hands_), last_key_, study_line());
    if (log_) log_->finish();
  }

 private:
  bool read_keys() {
    bool running = true;
    for (int key = cli::read_key(); key >= 0; key = cli::read_key()) {
      if (key == 'q') running = false;
      const bool used = (experimenter_ && experimenter_->key(key)) || apply_key(key, hands_, *top_);
      if (used) last_key_ = key == ' ' ? std::string("space") : std::string(1, static_cast<char>(key));
    }
    return running;
  }

  std::string study_line() const { return experimenter_ ? experimenter_->status() : std::string(); }

  core::BrainConfig brain_;
  study::SimArena sim_;
  std::unique_ptr<study::SessionLog> log_;
  std::unique_ptr<std::ofstream> trace_file_;
  std::unique_ptr<study::BrainTrace> trace_;
  std::unique_ptr<study::TracedArena> traced_;
  study::Arena* top_ = &sim_;
  std::unique_ptr<study::InProcessStudy> experimenter_;
  Hands hands_;
  std::string last_key_ = "-";
};

Options read_options(cli::Arguments& args) {
  Options o;
  o.config_path = args.option("config", std::string(KLOPFDOG_CONFIG_DIR) + "/natural-training.yaml");
  o.seed = std::stoull(args.option("seed", "1"));
  o.speed = std::stod(args.option("speed", "1"));
  o.seconds = std::stod(args.option("seconds", "0"));
  o.ascii = args.flag("ascii");
  o.trace_path = args.option("trace", "");
  o.log_path = args.option("log", "");
  o.study = args.flag("study");
  o.subject = std::stoi(args.option("subject", "0"));
  args.positional();
  if (o.study && o.log_path.empty())
    throw cli::UsageError("--study needs --log: the marks go into the session's log");
  if (!(o.speed > 0 && o.speed <= 100)) throw cli::UsageError("--speed must be above 0 and at most 100");
  return o;
}

}  // namespace

// Reading the options, the configurations and opening the files is the input; the
// session at the keyboard is the job.
int main(int argc, char** argv) {
  return cli::run_command("klopfdog teach", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = read_options(args);
    auto session = std::make_shared<Session>(options);
    return [session, options] {
      session->run(options);
      return cli::kExitOk;
    };
  });
}
