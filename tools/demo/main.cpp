// klopfdog demo: a scripted person trains the learning core headless, the way the
// paper's subjects trained the dog: each back button pressed, then the US of the
// wanted action 0.1 to 0.3 s later and held for a second, until the button alone
// works. Sensor updates come every 32 ms and the brain steps at its period_ms.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cli.hpp"
#include "klopfdog/core/config_file.hpp"
#include "klopfdog/core/network.hpp"
#include "klopfdog/core/period_sampler.hpp"

namespace {

using namespace klopfdog;

constexpr std::int64_t kSensorUpdateUs = 32000;

struct Press {
  int input;
  std::int64_t from_us, until_us;
};

class Trainee {
 public:
  explicit Trainee(const core::BrainConfig& config)
      : config_(config),
        network_(config),
        sampler_(config.period_ms, static_cast<int>(config.inputs.size())),
        stimuli_(config.inputs.size()) {}

  // Lets time pass with these presses (times relative to now); returns the actions selected.
  std::vector<int> live(const std::vector<Press>& presses, std::int64_t duration_us) {
    std::vector<int> selected;
    const std::int64_t start = now_;
    for (; now_ < start + duration_us; now_ += kSensorUpdateUs) {
      for (auto& s : stimuli_) s = 0.0;
      for (const auto& p : presses) {
        if (now_ - start >= p.from_us && now_ - start < p.until_us)
          stimuli_[static_cast<std::size_t>(p.input)] = 1.0;
      }
      if (sampler_.feed(now_, stimuli_)) {
        const int action = network_.step(sampler_.sample());
        if (action != core::kNoAction) selected.push_back(action);
      }
    }
    return selected;
  }
  const core::Network& network() const { return network_; }
  std::int64_t now() const { return now_; }

 private:
  core::BrainConfig config_;
  core::Network network_;
  core::PeriodSampler sampler_;
  std::vector<double> stimuli_;
  std::int64_t now_ = 0;
};

bool only(const std::vector<int>& selected, int action) {
  if (selected.empty()) return false;
  for (int a : selected) {
    if (a != action) return false;
  }
  return true;
}

const char* const kButtons[] = {"back_front", "back_middle", "back_rear"};

// Pairs each button with its action's US until the button alone triggers the action,
// as a person would, and says how it went.
int train_like_a_person(const core::BrainConfig& config, unsigned seed, const std::string& path) {
  Trainee dog(config);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> lead_s(0.1, 0.3);
  std::printf("klopfdog demo: %s model, period %d ms, theta %.2f (%s)\n", core::model_name(config.model),
              config.period_ms, config.threshold, path.c_str());
  int conditioned = 0;
  for (std::size_t j = 0; j < config.neurons.size(); ++j) {
    const int button = config.input_index(kButtons[j]);
    const int us = config.input_index(config.neurons[j].us);
    int pairings = 0;
    bool works = false;
    while (!works && pairings < 10) {
      ++pairings;
      const auto lead = static_cast<std::int64_t>(lead_s(random) * 1e6);
      dog.live({{button, 0, lead + 1000000}, {us, lead, lead + 1000000}}, lead + 3000000);
      Trainee probe = dog;  // the person tries the button on its own
      works = only(probe.live({{button, 0, 1000000}}, 2000000), static_cast<int>(j));
    }
    std::printf("  %-11s -> %-8s %s after %d pairing%s (net weight %.3f)\n", kButtons[j],
                config.neurons[j].action.c_str(), works ? "conditioned" : "NOT conditioned", pairings,
                pairings == 1 ? "" : "s", dog.network().net_weight(static_cast<int>(j), button));
    conditioned += works ? 1 : 0;
  }
  std::printf("  %.1f s of training in %lld brain steps\n", static_cast<double>(dog.now()) * 1e-6,
              dog.network().steps());
  if (conditioned == static_cast<int>(config.neurons.size())) {
    std::puts("klopfdog demo: all three buttons conditioned; each button alone now triggers its action");
    return cli::kExitOk;
  }
  std::puts("klopfdog demo: training failed");
  return cli::kExitFailure;
}

}  // namespace

// Reading the configuration is the input; training the dog is the job.
int main(int argc, char** argv) {
  const std::string usage = "usage: klopfdog demo [--config BRAIN.yaml] [--seed N]\n";
  return cli::run_command("klopfdog demo", usage, argc, argv, [](cli::Arguments& args) -> cli::Job {
    const auto path = args.option("config", std::string(KLOPFDOG_CONFIG_DIR) + "/natural-training.yaml");
    const unsigned seed = static_cast<unsigned>(std::stoul(args.option("seed", "1")));
    args.positional();
    const auto config = core::load_brain_config(path);
    if (config.neurons.size() > std::size(kButtons))
      throw cli::UsageError("the demo trains at most three actions, one per back button");
    for (std::size_t j = 0; j < config.neurons.size(); ++j) {
      if (config.input_index(kButtons[j]) < 0)
        throw cli::UsageError(std::string("the config has no input ") + kButtons[j]);
    }
    return [config, seed, path] { return train_like_a_person(config, seed, path); };
  });
}
