// The study brain: installing a behaviour set (what each of the experimenter's keys
// costs the brain, between two frames), and a request answered over real LCM, as the
// console's select and the brain's BRAIN_INSTALLED travel (both ends in this process).
#include <benchmark/benchmark.h>

#include <vector>

#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/bridge/study_brain.hpp"
#include "klopfdog/bridge/validate.hpp"
#include "klopfdog/core/config_file.hpp"

namespace {

using namespace klopfdog;

class NoSink final : public bridge::BrainSink {
 public:
  void stimulus_event(const lcmt_stimulus_event&) noexcept override {}
  void brain_state(const lcmt_brain_state&) noexcept override {}
  void action_command(const lcmt_action_command&) noexcept override {}
};

core::StudySets shipped_sets() {
  return core::load_study_sets(std::string(KLOPFDOG_CONFIG_DIR) + "/study-sets.yaml");
}

lcmt_brain_select request(const std::string& set, std::int8_t phase, const std::string& action) {
  lcmt_brain_select select;
  bridge::prepare(select);
  select.set = set;
  select.phase = phase;
  select.action = action;
  return select;
}

// Two installs a round, back and forth, each with its answer encoded.
void BM_StudyBrainInstall(benchmark::State& state) {
  const auto sets = shipped_sets();
  NoSink sink;
  bridge::StudyBrain brain(sets, sink);
  const auto sit = request("unnatural", lcmt_brain_select::PHASE_FINDING_US, "sit");
  const auto training = request("natural", lcmt_brain_select::PHASE_TRAINING, "");
  std::vector<std::uint8_t> buffer(bridge::MaxBytes<lcmt_brain_installed>::value);
  for (auto _ : state) {
    for (const auto* r : {&sit, &training}) {
      const auto& answer = brain.select(*r);
      benchmark::DoNotOptimize(answer.encode(buffer.data(), 0, static_cast<int>(buffer.size())));
    }
  }
  state.SetItemsProcessed(2 * state.iterations());
}

// The console's request and the brain's answer over UDP multicast on loopback.
void BM_StudyBrainSelectOverLcm(benchmark::State& state) {
  const auto sets = shipped_sets();
  const std::string url = "udpm://239.255.76.67:7751?ttl=0";
  const bridge::Channels channels;
  bridge::LcmTransport brain_side(url), console_side(url);
  bridge::Publisher brain_out(brain_side), console_out(console_side);
  NoSink sink;
  bridge::StudyBrain brain(sets, sink);
  bridge::Inbox<lcmt_brain_select> selects(
      &brain_side, channels.brain_select,
      [&](const lcmt_brain_select& r) { brain_out.publish(channels.brain_installed, brain.select(r)); });
  std::int64_t answered = -1;
  bridge::Inbox<lcmt_brain_installed> answers(&console_side, channels.brain_installed,
                                              [&](const lcmt_brain_installed& a) { answered = a.request; });
  auto select = request("natural", lcmt_brain_select::PHASE_FINDING_US, "sit");
  for (auto _ : state) {
    ++select.request;
    console_out.publish(channels.brain_select, select);
    while (answered != select.request) {
      brain_side.handle(0);
      console_side.handle(0);
    }
  }
}

}  // namespace

BENCHMARK(BM_StudyBrainInstall);
BENCHMARK(BM_StudyBrainSelectOverLcm)->UseRealTime();
BENCHMARK_MAIN();
