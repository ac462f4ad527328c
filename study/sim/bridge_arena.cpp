#include "klopfdog/study/bridge_arena.hpp"
#include "klopfdog/study/simulated_hands.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "klopfdog/bridge/body_loop.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/sim/sim_body.hpp"
#include "klopfdog/study/sim_arena.hpp"

namespace klopfdog::study {

namespace {

constexpr auto kAckTimeout = std::chrono::milliseconds(5000);

// The brain's own output goes to `log_path`: it says why, should it fail.
pid_t start_brain(const BridgeArenaConfig& config, const std::string& yaml_path,
                  const std::string& log_path) {
  std::vector<std::string> words{config.brain_program, "--config", yaml_path, "--dog", config.dog};
  if (!config.lcm_url.empty()) words.insert(words.end(), {"--lcm-url", config.lcm_url});
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start the brain: fork failed");
  if (pid == 0) {
    if (std::FILE* log = std::fopen(log_path.c_str(), "w")) {
      ::dup2(::fileno(log), 1);
      ::dup2(::fileno(log), 2);
    }
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

// 17 significant digits: every double reads back as itself.
std::string brain_config_yaml(const core::BrainConfig& b) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "model" << YAML::Value << core::model_name(b.model);
  out << YAML::Key << "tau" << YAML::Value << b.tau;
  out << YAML::Key << "c" << YAML::Value << YAML::Flow << b.c;
  out << YAML::Key << "threshold" << YAML::Value << b.threshold;
  out << YAML::Key << "initial_cs_weight" << YAML::Value << b.initial_cs_weight;
  if (b.model == core::Model::klopf1988)
    out << YAML::Key << "neuron_threshold" << YAML::Value << b.neuron_threshold;
  out << YAML::Key << "min_weight" << YAML::Value << b.min_weight;
  out << YAML::Key << "max_weight" << YAML::Value << b.max_weight;
  out << YAML::Key << "period_ms" << YAML::Value << b.period_ms;
  out << YAML::Key << "inputs" << YAML::Value << YAML::Flow << b.inputs;
  out << YAML::Key << "neurons" << YAML::Value << YAML::BeginSeq;
  for (const auto& n : b.neurons) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "action" << YAML::Value << n.action << YAML::Key
        << "us" << YAML::Value << n.us << YAML::Key << "us_weight" << YAML::Value << n.us_weight
        << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

struct BridgeArena::Parts {
  explicit Parts(const BridgeArenaConfig& c)
      : config(c),
        body(body_config(c)),
        channels(c.dog),
        transport(bridge::resolve_lcm_url(c.lcm_url)),
        loop(body, transport, channels, hal::Calibration{}, bridge::Pace::kLockstep, {}),
        states(&transport, channels.brain_state, [this](const lcmt_brain_state& s) { on_state(s); }) {
    for (const auto& n : c.brain.neurons) actions.push_back(n.action);
    inputs.assign(c.brain.inputs.size(), 0.0);
    activities.assign(c.brain.neurons.size(), 0.0);
    weights.assign(c.brain.neurons.size() * c.brain.inputs.size(), 0.0);
  }

  static sim::SimBodyConfig body_config(const BridgeArenaConfig& c) {
    sim::SimBodyConfig body;
    body.world.seed = c.seed;
    return body;
  }

  void on_state(const lcmt_brain_state& s) {
    stepped = true;
    selected = s.selected;
    for (std::size_t i = 0; i < inputs.size() && i < s.inputs.size(); ++i) inputs[i] = s.inputs[i];
    for (std::size_t n = 0; n < activities.size() && n < s.activity.size(); ++n) {
      activities[n] = s.activity[n];
      for (std::size_t i = 0; i < inputs.size() && i < s.net_weight[n].size(); ++i) {
        weights[n * inputs.size() + i] = s.net_weight[n][i];
      }
    }
  }

  void wait_for_brain() {
    const auto until = std::chrono::steady_clock::now() + kAckTimeout;
    while (!loop.link().brain_heard() && std::chrono::steady_clock::now() < until) transport.handle(20);
    if (!loop.link().brain_heard()) {
      std::ifstream log(log_path);
      const std::string said((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
      throw std::runtime_error("the brain (" + config.brain_program + ") was never heard: " + said);
    }
  }

  void observe() { observe_truth(body, start_time_s, observation); }

  BridgeArenaConfig config;
  sim::SimBody body;
  bridge::Channels channels;
  bridge::LcmTransport transport;
  bridge::BodyLoop loop;
  bridge::Inbox<lcmt_brain_state> states;
  std::vector<std::string> actions;
  std::vector<double> inputs, activities, weights;
  Observation observation;
  SimulatedHands hands;
  bool stepped = false;
  int selected = -1;
  double start_time_s = 0.0;
  pid_t brain = -1;
  std::string yaml_path, log_path;
};

BridgeArena::BridgeArena(const BridgeArenaConfig& config) : parts_(std::make_unique<Parts>(config)) {
  auto& p = *parts_;
  p.yaml_path = (std::filesystem::path(config.work_dir) / (config.dog + ".yaml")).string();
  p.log_path = (std::filesystem::path(config.work_dir) / (config.dog + ".log")).string();
  std::ofstream(p.yaml_path) << brain_config_yaml(config.brain);
  start_simulated_dog(p.body);  // an arena without a running dog cannot be: it throws the reason
  p.start_time_s = p.body.ground_truth().time_s;
  p.brain = start_brain(config, p.yaml_path, p.log_path);
  p.wait_for_brain();
  p.observe();  // as SimArena: the first update is the first advance()
}

BridgeArena::~BridgeArena() {
  auto& p = *parts_;
  if (p.brain > 0) {
    ::kill(p.brain, SIGTERM);
    int status = 0;
    ::waitpid(p.brain, &status, 0);
  }
  std::error_code ignored;
  std::filesystem::remove(p.yaml_path, ignored);
  std::filesystem::remove(p.log_path, ignored);
}

void BridgeArena::act(const TrainerAct& act) {
  if (parts_->hands.act(parts_->body.trainer(), act)) observe_ball(parts_->body, parts_->observation);
}
void BridgeArena::install_brain(const core::BrainConfig&) {
  throw std::logic_error("a brain over LCM swaps its sets as a study brain, on BRAIN_SELECT");
}

const Observation& BridgeArena::advance() {
  auto& p = *parts_;
  auto& o = p.observation;
  p.hands.hold_ball_in_front(p.body.trainer());
  p.stepped = false;
  if (!p.loop.step()) {
    o.fallen = p.body.health() == hal::Health::kFault;
    o.time_s += 0.032;
    return o;
  }
  // Lockstep: the ack comes after the step's command and state, so both are in.
  if (!p.loop.link().wait_for_ack(kAckTimeout))
    throw std::runtime_error("the brain did not ack a sensor update");
  const auto& update = p.loop.last_update();
  o.brain_stepped = p.stepped;
  if (p.stepped) o.selected = p.selected;
  o.stimuli = p.loop.stimuli();
  o.utime = update.utime;
  o.posture = update.posture;
  o.body_action = update.action;
  p.observe();
  return o;
}

const Observation& BridgeArena::observation() const { return parts_->observation; }
const std::vector<std::string>& BridgeArena::brain_inputs() const { return parts_->config.brain.inputs; }
const std::vector<std::string>& BridgeArena::brain_actions() const { return parts_->actions; }
double BridgeArena::activity(int n) const { return parts_->activities[static_cast<std::size_t>(n)]; }
double BridgeArena::net_weight(int n, int i) const {
  return parts_->weights[static_cast<std::size_t>(n) * parts_->inputs.size() + static_cast<std::size_t>(i)];
}
double BridgeArena::brain_input(int i) const { return parts_->inputs[static_cast<std::size_t>(i)]; }

ArenaFactory simulated_dog(const std::string& brain_program, const std::string& lcm_url) {
  if (brain_program.empty()) {
    return
        [](const core::BrainConfig& brain, std::uint64_t seed, const std::string&) -> std::unique_ptr<Arena> {
          return std::make_unique<SimArena>(SimArenaConfig{brain, seed, true});
        };
  }
  return [brain_program, lcm_url](const core::BrainConfig& brain, std::uint64_t seed,
                                  const std::string&) -> std::unique_ptr<Arena> {
    static int trials = 0;  // per process: the study's workers are processes of their own
    BridgeArenaConfig bridge;
    bridge.brain = brain;
    bridge.seed = seed;
    bridge.brain_program = brain_program;
    bridge.dog = "k" + std::to_string(::getpid()) + "-" + std::to_string(++trials);
    bridge.lcm_url = lcm_url;
    bridge.work_dir = std::filesystem::temp_directory_path().string();
    return std::make_unique<BridgeArena>(bridge);
  };
}

}  // namespace klopfdog::study
