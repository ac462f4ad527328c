// Acquisition as a person really pairs: the button first, the US 0.1 to 0.3 s
// later and held about a second, sampled every 32 ms and stepped by the brain's
// own period logic at the default period_ms. One button at a time, then all
// three trained together, as a person trains the dog.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/human_trainer.hpp"
#include "brain_fixtures.hpp"
#include "klopfdog/core/network.hpp"
#include "klopfdog/core/period_sampler.hpp"

using klopfdog::core::BrainConfig;
using klopfdog::core::kNoAction;
using klopfdog::core::Model;
using klopfdog::core::Network;
using klopfdog::core::PeriodSampler;
using klopfdog::test::kSensorPeriodUs;
using klopfdog::test::Script;

namespace {

struct Session {
  BrainConfig config;
  Network network;
  PeriodSampler sampler;
  std::int64_t utime = 0;
  std::vector<double> stimuli;
  explicit Session(const BrainConfig& c)
      : config(c),
        network(c),
        sampler(c.period_ms, static_cast<int>(c.inputs.size())),
        stimuli(c.inputs.size()) {}

  // Plays a script that starts now, then `rest_s` of nothing; returns every
  // action selected meanwhile.
  std::vector<int> play(const Script& script, double rest_s = 0.5) {
    std::vector<int> selected;
    const std::int64_t start = utime;
    const auto end = start + static_cast<std::int64_t>((script.end_s() + rest_s) * 1e6);
    for (; utime < end; utime += kSensorPeriodUs) {
      script.sample(static_cast<double>(utime - start) * 1e-6, stimuli);
      if (sampler.feed(utime, stimuli)) {
        const int action = network.step(sampler.sample());
        if (action != kNoAction) selected.push_back(action);
      }
    }
    return selected;
  }
};

int input(const BrainConfig& config, const char* name) { return config.input_index(name); }

// Each back button with its own US and the action it is to select (the natural set).
struct Binding {
  const char *button, *us, *action;
};
constexpr Binding kBindings[] = {
    {"back_front", "ball", "forward"}, {"back_middle", "chin", "sit"}, {"back_rear", "chest", "backward"}};

// One pairing: the button at `phase`, the US `lead` seconds later, both held ~1 s.
Script pairing(int button, int us, double phase, double lead) {
  Script script;
  script.hold(button, phase, phase + lead + 1.0);
  script.hold(us, phase + lead, phase + lead + 1.0);
  return script;
}

Script button_alone(int button) {
  Script script;
  script.hold(button, 0.05, 1.05);
  return script;
}

// Pairs until the button alone works; returns how many pairings it took (99: never).
int pairings_until_conditioned(Model model, const char* button, const char* us, const char* action,
                               double phase, double lead) {
  Session session(klopfdog::test::natural_training_brain(model));
  const int b = input(session.config, button);
  const int u = input(session.config, us);
  const int wanted = session.config.neuron_index(action);
  session.play(Script{});  // settle
  for (int pairings = 1; pairings <= 10; ++pairings) {
    session.play(pairing(b, u, phase, lead));
    Session probe = session;  // probe a copy, so probing does not teach
    const auto selected = probe.play(button_alone(b));
    if (!selected.empty()) {
      for (int a : selected) EXPECT_EQ(a, wanted) << button << " triggered the wrong action";
      return pairings;
    }
  }
  return 99;
}

// A person trains all three buttons: five pairings of each button with its own
// US, either the three in turn each round or all five of one button before the next.
enum class Order { in_turns, one_after_another };
constexpr int kRounds = 5;
constexpr double kRestBetweenPairingsS = 1.0;

const char* order_name(Order order) { return order == Order::in_turns ? "in turns" : "one after another"; }

Session trained_together(Model model, Order order, double phase, double lead) {
  Session session(klopfdog::test::natural_training_brain(model));
  session.play(Script{});  // settle
  for (int n = 0; n < 3 * kRounds; ++n) {
    const Binding& binding = kBindings[order == Order::in_turns ? n % 3 : n / kRounds];
    const int b = input(session.config, binding.button);
    const int u = input(session.config, binding.us);
    session.play(pairing(b, u, phase, lead), kRestBetweenPairingsS);
  }
  return session;
}

// Each button alone must select its own action, and nothing else; probed on
// copies, so probing does not teach.
void expect_each_button_selects_only_its_action(const Session& trained, const std::string& where) {
  for (const auto& binding : kBindings) {
    Session probe = trained;
    const auto selected = probe.play(button_alone(input(trained.config, binding.button)));
    const int wanted = trained.config.neuron_index(binding.action);
    std::string wrong;
    for (int a : selected) {
      const std::string name = " " + trained.config.neurons[static_cast<std::size_t>(a)].action;
      if (a != wanted && wrong.find(name) == std::string::npos) wrong += name;
    }
    EXPECT_FALSE(selected.empty()) << where << ": " << binding.button << " selected nothing";
    EXPECT_TRUE(wrong.empty()) << where << ": " << binding.button << " selected" << wrong;
  }
}

// On every neuron its own button weighs more than either other button.
void expect_own_button_weighs_most(const Session& trained, const std::string& where) {
  for (const auto& own : kBindings) {
    const int neuron = trained.config.neuron_index(own.action);
    const double mine = trained.network.net_weight(neuron, input(trained.config, own.button));
    for (const auto& other : kBindings) {
      if (&other == &own) continue;
      const double theirs = trained.network.net_weight(neuron, input(trained.config, other.button));
      EXPECT_LT(theirs, mine) << where << ": on " << own.action << ", " << other.button << " weighs "
                              << theirs << ", its own " << own.button << " " << mine;
    }
  }
}

void expect_discrimination(Order order) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    for (double lead = 0.10; lead <= 0.3001; lead += 0.05) {
      for (double phase = 0.0; phase < 0.096; phase += 0.008) {  // every alignment with the period
        const Session trained = trained_together(model, order, phase, lead);
        ASSERT_EQ(trained.config.period_ms, 96);
        const std::string where = std::string(model_name(model)) + ", " + order_name(order) + ", lead " +
                                  std::to_string(lead) + " s, phase " + std::to_string(phase) + " s";
        expect_each_button_selects_only_its_action(trained, where);
        expect_own_button_weighs_most(trained, where);
      }
    }
  }
}

}  // namespace

TEST(Acquisition, DefaultPeriodIs96ms) { EXPECT_EQ(BrainConfig{}.period_ms, 96); }

TEST(Acquisition, HumanPairingConditionsWithinFivePairings) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    for (const auto& binding : kBindings) {
      for (double lead = 0.10; lead <= 0.3001; lead += 0.05) {
        for (double phase = 0.0; phase < 0.096; phase += 0.008) {  // every alignment with the period
          const int n =
              pairings_until_conditioned(model, binding.button, binding.us, binding.action, phase, lead);
          EXPECT_LE(n, 5) << model_name(model) << " " << binding.button << " lead " << lead << " s, phase "
                          << phase << " s";
        }
      }
    }
  }
}

TEST(Acquisition, ButtonAloneDoesNothingBeforeTraining) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    Session session(klopfdog::test::natural_training_brain(model));
    for (const char* button : {"back_front", "back_middle", "back_rear"}) {
      EXPECT_TRUE(session.play(button_alone(input(session.config, button))).empty());
    }
  }
}

TEST(Acquisition, SimultaneousPressesInOneStepDoNotCondition) {
  // Onsets in the same sensor update always share a brain step: Klopf's rule
  // (k from 1) sees no CS before the US.
  Session session(klopfdog::test::natural_training_brain(Model::klopf1988));
  const int b = input(session.config, "back_front");
  const int u = input(session.config, "ball");
  for (int i = 0; i < 10; ++i) session.play(pairing(b, u, 0.0, 0.0));
  EXPECT_TRUE(session.play(button_alone(b)).empty());
}

// With all three buttons trained, each selects its own action and nothing else:
// both models, every lead from 0.1 to 0.3 s, every alignment with the period.
TEST(Discrimination, ThreeButtonsTrainedInTurns) { expect_discrimination(Order::in_turns); }

TEST(Discrimination, ThreeButtonsTrainedOneAfterAnother) { expect_discrimination(Order::one_after_another); }

TEST(PeriodSampler, StepsOnBoundariesAndKeepsShortTouches) {
  PeriodSampler sampler(96, 1);
  const double on[1] = {1.0};
  const double off[1] = {0.0};
  EXPECT_TRUE(sampler.feed(0, off));
  EXPECT_FALSE(sampler.feed(32000, on));  // a 32 ms touch between steps...
  EXPECT_FALSE(sampler.feed(64000, off));
  EXPECT_TRUE(sampler.feed(96000, off));
  EXPECT_EQ(sampler.sample()[0], 1.0);  // ...is still seen by the next step
  EXPECT_FALSE(sampler.feed(128000, off));
  EXPECT_FALSE(sampler.feed(160000, off));
  EXPECT_TRUE(sampler.feed(192000, off));
  EXPECT_EQ(sampler.sample()[0], 0.0);
  EXPECT_TRUE(sampler.feed(1000, off));  // time went backwards: a body restarted
  EXPECT_TRUE(sampler.restarted());
}
