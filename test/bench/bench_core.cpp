// One brain step of the study's network (7 inputs, 3 actions, tau = 5), the core's
// against the floor's (test/core/floor_network.hpp: the same arithmetic written by
// hand for this shape), for both models, on a human-paced and on a random stream.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "brain_fixtures.hpp"
#include "floor_network.hpp"
#include "klopfdog/core/network.hpp"

namespace {

using klopfdog::core::Model;
using klopfdog::core::Network;
using klopfdog::test::FloorNetwork;

constexpr std::size_t kInputs = 7;
constexpr std::size_t kSteps = 4096;  // a power of two: the stream repeats by masking

// Each input toggles between 0 and 1 with `change_probability` per step: 0.05 is a
// person's training session (a press every ~2 s per input), 0.5 is random input.
std::vector<double> session_inputs(double change_probability) {
  std::mt19937 random(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> inputs(kInputs * kSteps);
  std::vector<double> held(kInputs, 0.0);
  for (std::size_t t = 0; t < kSteps; ++t) {
    for (std::size_t i = 0; i < kInputs; ++i) {
      if (unit(random) < change_probability) held[i] = 1.0 - held[i];
      inputs[t * kInputs + i] = held[i];
    }
  }
  return inputs;
}

// Runs a fresh core and a fresh floor over the stream; false unless every step
// selects the same action and the final net weights agree within 1e-12.
template <Model kModel>
bool floor_agrees(const std::vector<double>& inputs) {
  const auto config = klopfdog::test::natural_training_brain(kModel);
  Network network(config);
  FloorNetwork<kModel> floor(config);
  for (std::size_t t = 0; t < kSteps; ++t) {
    if (network.step({&inputs[t * kInputs], kInputs}) != floor.step(&inputs[t * kInputs])) return false;
  }
  for (int j = 0; j < FloorNetwork<kModel>::kNeurons; ++j) {
    for (int i = 0; i < FloorNetwork<kModel>::kInputs; ++i) {
      if (!(std::abs(network.net_weight(j, i) - floor.net_weight(j, i)) <= 1e-12)) return false;
    }
  }
  return true;
}

// This thread's CPU time: on a machine others share, time spent descheduled would
// otherwise land on whichever of the pair ran then.
double thread_ns() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e9 + static_cast<double>(now.tv_nsec);
}

// Runs one pass over the stream (kSteps steps); returns this thread's CPU ns per step.
template <typename Stepper>
double pass_ns(const std::vector<double>& inputs, Stepper&& step) {
  const double start = thread_ns();
  for (std::size_t t = 0; t < kSteps; ++t) benchmark::DoNotOptimize(step(&inputs[t * kInputs]));
  return (thread_ns() - start) / static_cast<double>(kSteps);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

struct PairTimes {
  double core_ns;
  double floor_ns;
  double ratio;
};

// A core and a floor step through the stream in turn, one pass each per round, so
// both see the same load; medians over the rounds.
template <Model kModel>
PairTimes time_pair(const std::vector<double>& inputs, int rounds) {
  const auto config = klopfdog::test::natural_training_brain(kModel);
  Network network(config);
  FloorNetwork<kModel> floor(config);
  std::vector<double> core_ns, floor_ns, ratios;
  for (int round = 0; round < rounds; ++round) {
    core_ns.push_back(pass_ns(inputs, [&](const double* x) { return network.step({x, kInputs}); }));
    floor_ns.push_back(pass_ns(inputs, [&](const double* x) { return floor.step(x); }));
    ratios.push_back(core_ns.back() / floor_ns.back());
  }
  return {median(core_ns), median(floor_ns), median(ratios)};
}

// The core's step. Its counters come from time_pair: `ratio` is core / floor in CPU
// time per step, measured in alternation.
template <Model kModel>
void core_step(benchmark::State& state, double change_probability) {
  const auto inputs = session_inputs(change_probability);
  if (!floor_agrees<kModel>(inputs)) {
    state.SkipWithError("the floor and the core disagree on the stream");
    return;
  }
  Network network(klopfdog::test::natural_training_brain(kModel));
  std::size_t t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(network.step({&inputs[(t++ & (kSteps - 1)) * kInputs], kInputs}));
  }
  // A brief run (the ctest smoke run) gets a brief comparison too.
  const PairTimes pair = time_pair<kModel>(inputs, state.iterations() < 1000000 ? 3 : 101);
  state.counters["core_ns"] = pair.core_ns;
  state.counters["floor_ns"] = pair.floor_ns;
  state.counters["ratio"] = pair.ratio;
  state.counters["state_bytes"] = static_cast<double>(network.state_bytes());
}

// The floor's step alone, the other half of each pair.
template <Model kModel>
void floor_step(benchmark::State& state, double change_probability) {
  const auto inputs = session_inputs(change_probability);
  if (!floor_agrees<kModel>(inputs)) {
    state.SkipWithError("the floor and the core disagree on the stream");
    return;
  }
  FloorNetwork<kModel> floor(klopfdog::test::natural_training_brain(kModel));
  std::size_t t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(floor.step(&inputs[(t++ & (kSteps - 1)) * kInputs]));
}

void BM_StepKlopf1988Training(benchmark::State& state) { core_step<Model::klopf1988>(state, 0.05); }
void BM_FloorKlopf1988Training(benchmark::State& state) { floor_step<Model::klopf1988>(state, 0.05); }
void BM_StepKlopf1988Random(benchmark::State& state) { core_step<Model::klopf1988>(state, 0.5); }
void BM_FloorKlopf1988Random(benchmark::State& state) { floor_step<Model::klopf1988>(state, 0.5); }
void BM_StepPaperTraining(benchmark::State& state) { core_step<Model::paper>(state, 0.05); }
void BM_FloorPaperTraining(benchmark::State& state) { floor_step<Model::paper>(state, 0.05); }
void BM_StepPaperRandom(benchmark::State& state) { core_step<Model::paper>(state, 0.5); }
void BM_FloorPaperRandom(benchmark::State& state) { floor_step<Model::paper>(state, 0.5); }

}  // namespace

BENCHMARK(BM_StepKlopf1988Training);
BENCHMARK(BM_FloorKlopf1988Training);
BENCHMARK(BM_StepKlopf1988Random);
BENCHMARK(BM_FloorKlopf1988Random);
BENCHMARK(BM_StepPaperTraining);
BENCHMARK(BM_FloorPaperTraining);
BENCHMARK(BM_StepPaperRandom);
BENCHMARK(BM_FloorPaperRandom);
BENCHMARK_MAIN();
