// The learning rule, step by step, against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "brain_fixtures.hpp"
#include "floor_network.hpp"
#include "klopfdog/core/network.hpp"

using klopfdog::core::kNoAction;
using klopfdog::core::Model;
using klopfdog::core::Network;
using klopfdog::test::natural_training_brain;
using klopfdog::test::two_input_brain;

namespace {
int step(Network& network, double cs, double us) {
  const double stimuli[2] = {cs, us};
  return network.step(stimuli);
}
}  // namespace

// klopf1988, tau 2, c = (2, 1): a CS onset one step before the US, then the CS alone.
TEST(Klopf1988, HandComputedSteps) {
  Network net(two_input_brain(Model::klopf1988));
  EXPECT_DOUBLE_EQ(net.net_weight(0, 0), 0.0);  // +0.1 excitatory, -0.1 inhibitory
  step(net, 0, 0);
  EXPECT_EQ(step(net, 1, 0), kNoAction);  // CS onset: y = 0, nothing to learn yet
  EXPECT_DOUBLE_EQ(net.activity(0), 0.0);
  EXPECT_EQ(step(net, 1, 1), 0);  // US: y 0 -> 1, dy = 1
  // excitatory: 0.1 + 1 * c1 * 0.1 * 1 = 0.3; inhibitory: -0.1 + 0.2 -> floored at -0.1
  EXPECT_NEAR(net.excitatory(0, 0), 0.3, 1e-15);
  EXPECT_NEAR(net.inhibitory(0, 0), -0.1, 1e-15);
  EXPECT_NEAR(net.net_weight(0, 0), 0.2, 1e-15);
  step(net, 1, 1);  // dy = 0
  step(net, 0, 0);  // dy = -1, but no onset within tau
  EXPECT_NEAR(net.net_weight(0, 0), 0.2, 1e-15);
  EXPECT_EQ(step(net, 1, 0), kNoAction);  // CS alone: y = 0.2, below theta
  EXPECT_NEAR(net.activity(0), 0.2, 1e-15);
  step(net, 0, 0);  // dy = -0.2 one step after the onset: both synapses lose 0.2 * 2 * |w|
  EXPECT_NEAR(net.excitatory(0, 0), 0.3 - 0.2 * 2 * 0.3, 1e-15);
  EXPECT_NEAR(net.inhibitory(0, 0), -0.1 - 0.2 * 2 * 0.1, 1e-15);
}

// The paper's equations: one signed synapse starting at 0, signed input changes.
TEST(Paper, HandComputedSteps) {
  Network net(two_input_brain(Model::paper));
  EXPECT_DOUBLE_EQ(net.net_weight(0, 0), 0.0);  // change 5: a learned weight starts at 0
  step(net, 0, 0);
  step(net, 1, 0);  // m = 0: the CS adds nothing yet
  EXPECT_NEAR(net.activity(0), 0.0, 1e-15);
  step(net, 1, 1);  // m = 1, dm = 1: w = 0 + 1 * c1 * 0.1 (|w| floored) * 1
  const double w1 = 1.0 * 2.0 * 0.1;
  EXPECT_NEAR(net.net_weight(0, 0), w1, 1e-15);
  step(net, 1, 1);
  step(net, 0, 0);  // dm = -1: the CS offset happens at this step (k = 0), so nothing is learned
  EXPECT_NEAR(net.net_weight(0, 0), w1, 1e-15);
  step(net, 1, 0);  // dm = +w1, one step after the CS offset (ds = -1): w falls by w1 * 2 * w1
  EXPECT_NEAR(net.activity(0), w1, 1e-15);
  EXPECT_NEAR(net.net_weight(0, 0), w1 - w1 * 2.0 * w1, 1e-15);
}

// Change 6: with every input held, last step's weight change moves m, but that
// is not a change the inputs made, so nothing more is learned.
TEST(Paper, AWeightChangeAloneTeachesNothing) {
  auto config = two_input_brain(Model::paper);
  config.neurons[0].us_weight = 0.5;  // the US alone leaves room for the CS to raise m
  Network net(config);
  step(net, 0, 0);
  step(net, 1, 0);
  step(net, 1, 1);  // dm = 0.5, the CS onset 1 step back: w = 0 + 0.5 * c1 * 0.1 * 1
  const double w1 = 0.5 * 2.0 * 0.1;
  EXPECT_NEAR(net.net_weight(0, 0), w1, 1e-15);
  for (int held = 0; held < 4; ++held) {
    step(net, 1, 1);  // m rises by w1 at the first of these steps, within tau of the CS onset
    EXPECT_NEAR(net.activity(0), 0.5 + w1, 1e-15);
    EXPECT_EQ(net.net_weight(0, 0), w1) << "held step " << held;
  }
}

TEST(Paper, ZeroWeightStillLearns) {
  auto config = two_input_brain(Model::paper);
  config.initial_cs_weight = config.min_weight;
  Network net(config);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(1, 2);
  net.set_synapses(zero, zero);
  ASSERT_EQ(net.net_weight(0, 0), 0.0);
  step(net, 1, 0);
  step(net, 1, 1);
  EXPECT_GT(net.net_weight(0, 0), 0.0) << "|w| is floored at min_weight in the learning term";
}

TEST(Learning, CoincidentOnsetsLearnNothing) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    Network net(two_input_brain(model));
    const double before = net.net_weight(0, 0);
    step(net, 0, 0);
    step(net, 1, 1);                                       // both onsets in one step: k starts at 1
    for (int held = 0; held < 4; ++held) step(net, 1, 1);  // offsets beyond tau teach nothing either
    step(net, 0, 0);
    EXPECT_EQ(net.net_weight(0, 0), before) << model_name(model);
  }
}

TEST(Learning, UsBeforeCsLearnsNothingInKlopf1988) {
  Network net(two_input_brain(Model::klopf1988));
  step(net, 0, 0);
  step(net, 0, 1);  // US first
  step(net, 1, 1);  // CS joins: y already saturated, dy = 0
  for (int held = 0; held < 4; ++held) step(net, 1, 1);
  step(net, 0, 0);
  EXPECT_EQ(net.net_weight(0, 0), 0.0);
}

// A US that ends within tau steps of a CS onset lowers the net weight: the CS
// predicted the US's end. This is Klopf's conditioned inhibition, not a bug.
TEST(Learning, UsOffsetSoonAfterCsOnsetInhibits) {
  Network net(two_input_brain(Model::klopf1988));
  step(net, 0, 0);
  step(net, 1, 1);
  step(net, 1, 1);
  step(net, 0, 0);  // dy = -1, the CS onset two steps back: inhibitory grows by c2 * 0.1
  EXPECT_NEAR(net.inhibitory(0, 0), -0.2, 1e-15);
  EXPECT_NEAR(net.net_weight(0, 0), -0.1, 1e-15);
}

TEST(Learning, UsWeightsNeverChange) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    Network net(natural_training_brain(model));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double stimuli[7];
    for (int t = 0; t < 5000; ++t) {
      for (double& s : stimuli) s = unit(random) < 0.3 ? 1.0 : unit(random);
      net.step(stimuli);
      for (int j = 0; j < 3; ++j) {
        const int us = j == 0 ? 0 : (j == 1 ? 6 : 5);
        ASSERT_FALSE(net.is_learned(j, us));
        ASSERT_EQ(net.net_weight(j, us), 1.0);
      }
    }
  }
}

TEST(Learning, StaysFiniteAndBoundedUnderRandomProtocols) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      auto config = natural_training_brain(model);
      Network net(config);
      std::mt19937 random(seed);
      std::uniform_real_distribution<double> unit(-0.5, 1.5);  // out-of-range values included
      double stimuli[7];
      for (int t = 0; t < 20000; ++t) {
        for (double& s : stimuli) s = unit(random);
        if (t % 997 == 0) stimuli[t % 7] = std::numeric_limits<double>::quiet_NaN();
        net.step(stimuli);
        for (int j = 0; j < 3; ++j) {
          ASSERT_TRUE(std::isfinite(net.activity(j)));
          ASSERT_GE(net.activity(j), 0.0);
          ASSERT_LE(net.activity(j), 1.0);
          for (int i = 0; i < 7; ++i) {
            ASSERT_TRUE(std::isfinite(net.net_weight(j, i)));
            ASSERT_LE(std::abs(net.excitatory(j, i)), config.max_weight);
            ASSERT_LE(std::abs(net.inhibitory(j, i)), config.max_weight);
            if (model == Model::klopf1988 && net.is_learned(j, i)) {
              ASSERT_GE(net.excitatory(j, i), config.min_weight) << "excitatory synapses stay excitatory";
              ASSERT_LE(net.inhibitory(j, i), -config.min_weight) << "inhibitory synapses stay inhibitory";
            }
          }
        }
      }
    }
  }
}

TEST(Learning, SameInputsGiveBitIdenticalResults) {
  auto run = [](Model model) {
    Network net(natural_training_brain(model));
    std::mt19937 random(42);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double stimuli[7];
    double checksum = 0.0;
    for (int t = 0; t < 10000; ++t) {
      for (double& s : stimuli) s = unit(random) < 0.2 ? 1.0 : 0.0;
      checksum += net.step(stimuli) + net.activity(t % 3) + net.net_weight(t % 3, t % 7);
    }
    return checksum;
  };
  for (Model model : {Model::klopf1988, Model::paper}) EXPECT_EQ(run(model), run(model));
}

// Acquisition, then extinction by brief presentations of the CS alone.
TEST(Learning, Extinction) {
  for (Model model : {Model::klopf1988, Model::paper}) {
    Network net(two_input_brain(model));
    for (int trial = 0; trial < 4; ++trial) {  // the US outlasts tau, so its offset teaches nothing
      step(net, 1, 0);
      for (int held = 0; held < 4; ++held) step(net, 1, 1);
      for (int rest = 0; rest < 4; ++rest) step(net, 0, 0);
    }
    const double acquired = net.net_weight(0, 0);
    step(net, 1, 0);
    ASSERT_EQ(net.selected(), 0) << model_name(model) << ": the CS alone triggers A after acquisition";
    step(net, 0, 0);
    for (int trial = 0; trial < 10; ++trial) {
      step(net, 0, 0);
      step(net, 1, 0);
      step(net, 0, 0);
    }
    EXPECT_LT(net.net_weight(0, 0), acquired * 0.5) << model_name(model);
    step(net, 1, 0);
    EXPECT_EQ(net.selected(), kNoAction) << model_name(model) << ": extinguished";
  }
}

TEST(Selection, ThetaGatesTheWinner) {
  auto config = two_input_brain(Model::klopf1988);
  config.neurons[0].us_weight = 0.5;  // exactly theta: not above it
  Network net(config);
  EXPECT_EQ(step(net, 0, 1), kNoAction);
  config.neurons[0].us_weight = 0.51;
  Network above(config);
  EXPECT_EQ(step(above, 0, 1), 0);
}

TEST(Selection, TiesGoToTheNeuronDeclaredFirst) {
  klopfdog::core::BrainConfig config;
  config.inputs = {"x", "y"};
  config.neurons = {{"B", "y", 1.0}, {"A", "x", 1.0}};
  Network net(config);
  const double both[2] = {1.0, 1.0};
  EXPECT_EQ(net.step(both), 0);
  const double x_only[2] = {1.0, 0.0};
  EXPECT_EQ(net.step(x_only), 1);
}

TEST(Selection, LargestActivityWins) {
  klopfdog::core::BrainConfig config;
  config.inputs = {"x", "y"};
  config.neurons = {{"B", "y", 0.7}, {"A", "x", 0.9}};
  Network net(config);
  const double both[2] = {1.0, 1.0};
  EXPECT_EQ(net.step(both), 1);
}

TEST(Network, ResetHistoryKeepsWeights) {
  Network net(two_input_brain(Model::klopf1988));
  step(net, 1, 0);
  step(net, 1, 1);
  const double learned = net.net_weight(0, 0);
  net.reset_history();
  EXPECT_EQ(net.net_weight(0, 0), learned);
  EXPECT_EQ(net.activity(0), 0.0);
  EXPECT_EQ(net.selected(), kNoAction);
}

TEST(Network, StateIsSmallForThePapersNetwork) {
  Network net(natural_training_brain(Model::klopf1988));
  EXPECT_LE(net.state_bytes(), 8u * 1024u);
  std::printf("state of the paper's network: %zu bytes\n", net.state_bytes());
}

namespace {
// Steps a Network and the benchmark's hand-written floor (floor_network.hpp) side by
// side over `stream` (7 values a step); counts the steps where they differ at all.
template <Model kModel>
int steps_where_floor_differs(const std::vector<double>& stream) {
  const auto config = natural_training_brain(kModel);
  Network net(config);
  klopfdog::test::FloorNetwork<kModel> floor(config);
  int differing = 0;
  for (std::size_t t = 0; t + 7 <= stream.size(); t += 7) {
    bool same = net.step({&stream[t], 7}) == floor.step(&stream[t]);
    for (int j = 0; j < 3; ++j) {
      same = same && net.activity(j) == floor.activity(j);
      for (int i = 0; i < 7; ++i) same = same && net.net_weight(j, i) == floor.net_weight(j, i);
    }
    differing += same ? 0 : 1;
  }
  return differing;
}

// Presses toggling with `change_probability` a step, or (graded) values drawn from
// [-0.5, 1.5] with now and then a NaN or a -0.
std::vector<double> floor_stream(double change_probability, bool graded, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> stream(7 * 20000);
  double held[7] = {};
  for (std::size_t t = 0; t < stream.size(); ++t) {
    double& value = held[t % 7];
    if (unit(random) < change_probability) {
      value = graded ? 2.0 * unit(random) - 0.5 : 1.0 - value;
      if (graded && unit(random) < 0.02) value = unit(random) < 0.5 ? std::nan("") : -0.0;
    }
    stream[t] = value;
  }
  return stream;
}
}  // namespace

// bench_core measures the core against the floor, so both must compute the same step:
// every action, activity and weight bit for bit, on a person's pace and on random input.
TEST(Floor, ComputesTheNetworksStepBitForBit) {
  for (const bool graded : {false, true}) {
    for (const double change_probability : {0.05, 0.5}) {
      const auto stream = floor_stream(change_probability, graded, graded ? 7u : 5u);
      EXPECT_EQ(steps_where_floor_differs<Model::klopf1988>(stream), 0)
          << change_probability << " " << graded;
      EXPECT_EQ(steps_where_floor_differs<Model::paper>(stream), 0) << change_probability << " " << graded;
    }
  }
}
