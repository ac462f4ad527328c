// klopfdog brain: the remote brain. Subscribes to the body's sensor frames, runs
// the learning core and publishes what it does (docs/channels.md). Its only clock
// is the frames' utime; the wall clock only paces the idle heartbeat.
//
//   klopfdog brain --config BRAIN.yaml [--weights FILE] [--save-every S] [--dog NAME] [--lcm-url URL]
//   klopfdog brain --config BRAIN.yaml --replay LOG [--check] [--weights FILE] [--dog NAME]
//   klopfdog brain --study-sets SETS.yaml [--dog NAME] [--lcm-url URL]     (swaps sets on BRAIN_SELECT)
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "cli.hpp"
#include "klopfdog/bridge/brain_replay.hpp"
#include "klopfdog/bridge/brain_service.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/weights_file.hpp"
#include "klopfdog/robot/stimuli.hpp"

namespace {

using namespace klopfdog;

constexpr const char* kUsage =
    "usage: klopfdog brain --config BRAIN.yaml [--weights FILE] [--save-every S] [--dog NAME] [--lcm-url "
    "URL]\n"
    "       klopfdog brain --config BRAIN.yaml --replay LOG [--check] [--weights FILE] [--dog NAME]\n"
    "       klopfdog brain --study-sets SETS.yaml [--replay LOG [--check]] [--dog NAME] [--lcm-url URL]\n"
    "\n"
    "  --study-sets F   a study brain: installs the behaviour sets of F (config/study-sets.yaml) when the\n"
    "                   experimenter's console asks on BRAIN_SELECT, each afresh (docs/study.md); no "
    "--weights\n"
    "  --weights FILE   read at start when it exists (a bad file is refused), written every --save-every\n"
    "                   seconds of message time and at exit\n"
    "  --save-every S   seconds of message time between saves (default 60; 0 saves at exit only)\n"
    "  --dog NAME       prefix every channel with NAME/\n"
    "  --lcm-url URL    default $LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0\n"
    "  --replay LOG     feed an lcm-logger log's sensor frames to a fresh brain and print its trace\n"
    "  --check          with --replay: compare the brain states and action commands with those in the log,\n"
    "                   bit for bit (a log without sensor frames or brain states fails)\n";

struct Options {
  std::string config_path;
  std::string study_sets_path;
  std::string weights_path;
  double save_every_s = 60.0;
  std::string dog;
  std::string lcm_url;
  std::string replay_log;
  bool check = false;
};

std::vector<std::string> to_strings(auto names) { return {names.begin(), names.end()}; }

void check_for_body(const core::BrainConfig& config, const std::string& path) {
  std::vector<std::string> brain_actions;
  for (const actions::Action action : actions::kBrainActions)
    brain_actions.push_back(actions::action_name(action));
  core::check_names_for_body(config, path, brain_actions, to_strings(hal::kStimulusNames));
}

core::BrainConfig load_config_for_body(const std::string& path) {
  auto config = core::load_brain_config(path);
  check_for_body(config, path);
  return config;
}

core::StudySets load_study_sets_for_body(const std::string& path) {
  auto sets = core::load_study_sets(path);
  const auto folder = std::filesystem::path(path).parent_path();
  for (const auto& set : sets.sets) {
    check_for_body(set.training, (folder / set.training_file).string());
    check_for_body(set.finding, (folder / set.finding_file).string());
  }
  return sets;
}

// Saves the weights every `every_s` seconds of message time. A timeline that
// restarts (utime backwards) restarts the interval too.
class WeightsSaver {
 public:
  WeightsSaver(core::BrainConfig config, std::string path, double every_s)
      : config_(std::move(config)),
        path_(std::move(path)),
        every_us_(static_cast<std::int64_t>(every_s * 1e6)) {}

  void on_time(const core::Network& network, std::int64_t utime, bool restarted) {
    if (path_.empty() || every_us_ <= 0) return;
    if (!started_ || restarted) {
      started_ = true;
      last_us_ = utime;
    } else if (utime - last_us_ >= every_us_) {
      save(network);
      last_us_ = utime;
    }
  }
  const std::string& path() const { return path_; }
  bool save(const core::Network& network) {
    if (path_.empty()) return true;
    try {
      core::save_weights(network, config_, path_);
      return true;
    } catch (const std::exception& error) {
      std::fprintf(stderr, "klopfdog brain: cannot save the weights: %s\n", error.what());
      return false;
    }
  }

 private:
  core::BrainConfig config_;
  std::string path_;
  std::int64_t every_us_;
  std::int64_t last_us_ = 0;
  bool started_ = false;
};

// Without --check, the trace of the fresh brain; with it, the verdict: exit 1 when
// the log has nothing to check against or the replay differs from it.
int replay(const Options& options, const core::BrainConfig* config, const core::StudySets* sets) {
  const bridge::Channels channels(options.dog);
  const auto result = sets ? bridge::replay_study_log(options.replay_log, *sets, channels)
                           : bridge::replay_log(options.replay_log, *config, channels, options.weights_path,
                                                options.check ? nullptr : &std::cout);
  if (!options.check) return cli::kExitOk;
  const auto problem = bridge::check_replay(result, channels);
  if (!problem.empty()) {
    std::fprintf(
        stderr,
        "klopfdog brain --replay: %s (the log holds %lld sensor frames, %lld dropped, %zu brain states "
        "and %zu action commands)\n",
        problem.c_str(), result.frames, result.frames_dropped, result.recorded_states.size(),
        result.recorded_commands.size());
    return cli::kExitFailure;
  }
  std::printf(
      "replay: %zu brain states and %zu action commands from %lld sensor frames (%lld dropped), identical to "
      "the log\n",
      result.replayed_states.size(), result.replayed_commands.size(), result.frames, result.frames_dropped);
  return cli::kExitOk;
}

// Live on the channels until SIGINT/SIGTERM or an LCM failure.
int serve(bridge::BrainService& service, WeightsSaver& saver) {
  const auto& brain = service.runner().active();
  std::fprintf(stderr, "klopfdog brain: listening on %s (%s), %d inputs, %d actions%s\n",
               service.transport().url().c_str(), "SENSOR_FRAME", brain.network().inputs(),
               brain.network().neurons(),
               service.runner().is_study_brain() ? ", study sets on BRAIN_SELECT" : "");
  service.heartbeat(lcmt_heartbeat::STATE_STARTING);
  while (!cli::stop_requested) {
    if (!service.handle(static_cast<int>(bridge::kIdleHeartbeat.count()))) {
      std::fprintf(stderr, "klopfdog brain: LCM failed on %s\n", service.transport().url().c_str());
      service.heartbeat(lcmt_heartbeat::STATE_FAULT);
      saver.save(service.runner().active().network());
      return cli::kExitFailure;
    }
  }
  service.heartbeat(lcmt_heartbeat::STATE_SHUTTING_DOWN);
  const bool saved = saver.save(service.runner().active().network());
  std::fprintf(stderr, "klopfdog brain: stopped after %lld steps%s\n", service.runner().active().steps(),
               saver.path().empty() ? ""
               : saved              ? ", weights saved"
                                    : ", weights NOT saved");
  return saved ? cli::kExitOk : cli::kExitFailure;
}

void report_select(const lcmt_brain_select& request, const lcmt_brain_installed& answer) {
  std::fprintf(stderr, "klopfdog brain: request %lld: %s %s %s%s%s\n",
               static_cast<long long>(request.request),
               answer.accepted ? "installed" : "refused, runs on with", answer.set.c_str(),
               answer.action.empty() ? "training" : answer.action.c_str(), answer.accepted ? "" : ": ",
               answer.reason.c_str());
}

int run_live(const Options& options, const core::BrainConfig* config, const core::StudySets* sets,
             bool start_from_weights) {
  const bridge::Channels channels(options.dog);
  bridge::LcmTransport transport(bridge::resolve_lcm_url(options.lcm_url));
  // A study brain has no weights file (parse() refuses --weights with --study-sets).
  WeightsSaver saver(config ? *config : core::BrainConfig{}, options.weights_path, options.save_every_s);
  bridge::BrainService::Hooks hooks;
  hooks.updated = [&saver](const bridge::BrainNode& brain, const lcmt_sensor_frame& update) {
    saver.on_time(brain.network(), update.utime, brain.last_frame_restarted());
  };
  hooks.selected = report_select;
  std::optional<bridge::BrainService> service;
  if (sets)
    service.emplace(transport, channels, *sets, hooks);
  else
    service.emplace(transport, channels, *config, hooks);
  if (start_from_weights)
    core::load_weights(service->runner().active().network(), *config, options.weights_path);
  return serve(*service, saver);
}

Options parse(cli::Arguments& args) {
  Options options;
  options.config_path = args.option("config", "");
  options.study_sets_path = args.option("study-sets", "");
  options.weights_path = args.option("weights", "");
  options.save_every_s = std::stod(args.option("save-every", "60"));
  options.dog = args.option("dog", "");
  options.lcm_url = args.option("lcm-url", "");
  options.replay_log = args.option("replay", "");
  options.check = args.flag("check");
  if (!args.positional().empty()) throw cli::UsageError("unexpected argument");
  if (options.config_path.empty() == options.study_sets_path.empty())
    throw cli::UsageError("give either --config BRAIN.yaml or --study-sets SETS.yaml");
  if (!options.study_sets_path.empty() && !options.replay_log.empty() && !options.check)
    throw cli::UsageError("--replay with --study-sets needs --check (a study brain has no single trace)");
  if (!options.study_sets_path.empty() && !options.weights_path.empty())
    throw cli::UsageError("--weights does not go with --study-sets: every installed set starts afresh");
  if (options.save_every_s < 0) throw cli::UsageError("--save-every must be >= 0");
  if (!bridge::valid_dog_name(options.dog))
    throw cli::UsageError("bad --dog name: use 1 to 32 of A-Z a-z 0-9 _ -");
  return options;
}

}  // namespace

// The configuration, the study sets and a weights file to start from are read and
// checked before the brain listens: any problem with them is bad input.
int main(int argc, char** argv) {
  return cli::run_command("klopfdog brain", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto options = parse(args);
    std::optional<core::BrainConfig> config;
    std::optional<core::StudySets> sets;
    if (!options.study_sets_path.empty())
      sets = load_study_sets_for_body(options.study_sets_path);
    else
      config = load_config_for_body(options.config_path);
    const bool start_from_weights = !options.weights_path.empty() && options.replay_log.empty() &&
                                    std::filesystem::exists(options.weights_path);
    if (start_from_weights) {
      core::Network check(*config);
      core::load_weights(check, *config, options.weights_path);
      std::fprintf(stderr, "klopfdog brain: starting from the weights in %s\n", options.weights_path.c_str());
    }
    return [options, config, sets, start_from_weights] {
      cli::stop_on_signals();
      const auto* brain = config ? &*config : nullptr;
      const auto* study = sets ? &*sets : nullptr;
      if (!options.replay_log.empty()) return replay(options, brain, study);
      return run_live(options, brain, study, start_from_weights);
    };
  });
}
