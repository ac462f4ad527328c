// The brain's real-time path allocates nothing in steady state: decoding a frame
// into the preallocated message, stepping, encoding into the preallocated buffer
// and publishing the raw bytes over real LCM. Allocation counting replaces
// operator new and malloc for the whole binary, so it has a binary of its own.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "klopfdog/bridge/body_link.hpp"
#include "klopfdog/bridge/brain_node.hpp"
#include "klopfdog/bridge/study_brain.hpp"
#include "klopfdog/core/config_file.hpp"
#include "lcm_test_support.hpp"

namespace klopfdog {
namespace {

using test::AllocationScope;

// Frames that press, pair and release inputs, so every step learns and publishes
// stimulus events.
std::vector<std::vector<std::uint8_t>> scripted_frames(int count) {
  std::vector<std::vector<std::uint8_t>> frames;
  for (int i = 0; i < count; ++i) {
    hal::Stimuli stimuli{};
    const int phase = i % 60;
    stimuli[static_cast<std::size_t>(test::stimulus("back_front"))] = phase < 30 ? 1.0 : 0.0;
    stimuli[static_cast<std::size_t>(test::stimulus("chin"))] = phase >= 6 && phase < 36 ? 1.0 : 0.0;
    stimuli[static_cast<std::size_t>(test::stimulus("ball"))] = phase % 7 == 0 ? 1.0 : 0.0;
    const auto frame = test::make_frame(static_cast<std::int64_t>(i) * 32000, i * 4, stimuli);
    auto& bytes = frames.emplace_back(static_cast<std::size_t>(frame.getEncodedSize()));
    frame.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  }
  return frames;
}

class CountingSink final : public bridge::BrainSink {
 public:
  explicit CountingSink(bridge::Publisher& publisher) : publisher_(publisher) {}
  void stimulus_event(const lcmt_stimulus_event& m) noexcept override {
    sizes_ += publisher_.encode(m);
    ++events;
  }
  void brain_state(const lcmt_brain_state& m) noexcept override {
    sizes_ += publisher_.encode(m);
    ++states;
  }
  void action_command(const lcmt_action_command& m) noexcept override {
    sizes_ += publisher_.encode(m);
    ++commands;
  }
  long long events = 0, states = 0, commands = 0;

 private:
  bridge::Publisher& publisher_;
  long long sizes_ = 0;
};

TEST(BridgeNoAllocation, DecodeStepEncodeAllocatesNothing) {
  const auto config = core::load_brain_config(test::config_path("natural-training.yaml"));
  bridge::LcmTransport transport(test::test_url(7721));
  bridge::Publisher publisher(transport);
  CountingSink sink(publisher);
  bridge::BrainNode brain(config, sink);
  bridge::Inbox<lcmt_sensor_frame> inbox(nullptr, "SENSOR_FRAME",
                                         [&](const lcmt_sensor_frame& f) { brain.on_update(f); });
  const auto frames = scripted_frames(3000);
  for (int i = 0; i < 300; ++i)
    inbox.accept(frames[static_cast<std::size_t>(i)].data(), frames[static_cast<std::size_t>(i)].size());

  const auto before = sink;
  AllocationScope scope;
  for (std::size_t i = 300; i < frames.size(); ++i) {
    inbox.accept(frames[i].data(), frames[i].size());
    (void)brain.heartbeat(inbox.counters(), 0, lcmt_heartbeat::STATE_RUNNING, "");
  }
  EXPECT_EQ(scope.count(), 0) << "malloc counted: " << test::counts_malloc();
  // The counted frames did the work: every one accepted, a step every third (96 ms).
  EXPECT_EQ(inbox.counters().accepted, 3000);
  EXPECT_EQ(sink.states - before.states, 900);
  EXPECT_EQ(sink.commands - before.commands, 900);
  EXPECT_GT(sink.events - before.events, 90);
}

// A study brain's set swaps: each BRAIN_SELECT is decoded, installs a prepared
// brain afresh and its answer is encoded, between frames, all without allocating.
TEST(BridgeNoAllocation, StudyBrainSwapsAllocateNothing) {
  const auto sets = core::load_study_sets(test::config_path("study-sets.yaml"));
  bridge::LcmTransport transport(test::test_url(7724));
  bridge::Publisher publisher(transport);
  CountingSink sink(publisher);
  bridge::StudyBrain brain(sets, sink);
  bridge::Inbox<lcmt_sensor_frame> frames_in(nullptr, "SENSOR_FRAME",
                                             [&](const lcmt_sensor_frame& f) { brain.on_update(f); });
  long long accepted = 0;
  bridge::Inbox<lcmt_brain_select> selects_in(nullptr, "BRAIN_SELECT", [&](const lcmt_brain_select& r) {
    const auto& answer = brain.select(r);
    accepted += answer.accepted ? 1 : 0;
    (void)publisher.encode(answer);
  });
  // Every set's training and each behaviour alone, round and round.
  std::vector<std::vector<std::uint8_t>> selects;
  for (const auto& set : sets.sets) {
    std::vector<std::pair<std::int8_t, std::string>> variants{{lcmt_brain_select::PHASE_TRAINING, ""}};
    for (const auto& neuron : set.finding.neurons)
      variants.emplace_back(lcmt_brain_select::PHASE_FINDING_US, neuron.action);
    for (const auto& [phase, action] : variants) {
      lcmt_brain_select select;
      bridge::prepare(select);
      select.request = static_cast<std::int64_t>(selects.size());
      select.set = set.name;
      select.phase = phase;
      select.action = action;
      auto& bytes = selects.emplace_back(static_cast<std::size_t>(select.getEncodedSize()));
      select.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    }
  }
  const auto frames = scripted_frames(3000);
  const auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      if (i % 50 == 0) {
        const auto& select = selects[(i / 50) % selects.size()];
        selects_in.accept(select.data(), select.size());
      }
      frames_in.accept(frames[i].data(), frames[i].size());
    }
  };
  run(0, 50 * selects.size());  // every prepared brain has run once
  const auto before = sink;
  const auto accepted_before = accepted;
  AllocationScope scope;
  run(50 * selects.size(), frames.size());
  EXPECT_EQ(scope.count(), 0) << "malloc counted: " << test::counts_malloc();
  EXPECT_EQ(selects.size(), 8u) << "2 sets x (training + 3 behaviours alone)";
  EXPECT_EQ(accepted, 60) << "every select accepted";
  EXPECT_EQ(accepted - accepted_before, 52) << "the swaps counted: one every 50 frames";
  EXPECT_EQ(brain.installs(), 60);
  EXPECT_EQ(frames_in.counters().accepted, 3000);
  EXPECT_GT(sink.states - before.states, 800) << "the counted frames stepped the brains";
  EXPECT_EQ(sink.commands - before.commands, sink.states - before.states);
}

// The whole live path over LCM: the body publishes frames, the brain handles them
// in its LCM callback and publishes its answers, the body decodes those.
TEST(BridgeNoAllocation, LivePathOverLcmAllocatesNothing) {
  const auto config = core::load_brain_config(test::config_path("natural-training.yaml"));
  const auto url = test::test_url(7722);
  bridge::Channels channels;
  bridge::LcmTransport brain_transport(url);
  bridge::Publisher brain_publisher(brain_transport);
  bridge::LcmBrainSink sink(brain_publisher, channels);
  bridge::BrainNode brain(config, sink);
  std::optional<bridge::Inbox<lcmt_sensor_frame>> frames_in;
  frames_in.emplace(&brain_transport, channels.sensor_frame, [&](const lcmt_sensor_frame& f) {
    brain.on_update(f);
    brain_publisher.publish(channels.brain_heartbeat,
                            brain.heartbeat(frames_in->counters(), 0, lcmt_heartbeat::STATE_RUNNING, ""));
  });

  bridge::LcmTransport body_transport(url);
  std::int64_t acked = -1;
  long long commands = 0;
  bridge::Inbox<lcmt_heartbeat> acks(&body_transport, channels.brain_heartbeat,
                                     [&](const lcmt_heartbeat& m) { acked = m.last_frame_number; });
  bridge::Inbox<lcmt_action_command> command_in(&body_transport, channels.action_command,
                                                [&](const lcmt_action_command&) { ++commands; });
  const auto frames = scripted_frames(1500);
  const auto run = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i) {
      lcm_publish(body_transport.lcm(), channels.sensor_frame.c_str(), frames[i].data(),
                  static_cast<unsigned>(frames[i].size()));
      for (int tries = 0; tries < 1000 && acked != static_cast<std::int64_t>(i) * 4; ++tries) {
        brain_transport.handle(1);
        body_transport.handle(0);
      }
      ASSERT_EQ(acked, static_cast<std::int64_t>(i) * 4);
    }
  };
  run(0, 300);
  const auto commands_before = commands;
  AllocationScope scope;
  run(300, frames.size());
  EXPECT_EQ(scope.count(), 0) << "malloc counted: " << test::counts_malloc();
  EXPECT_EQ(frames_in->counters().accepted, 1500);
  EXPECT_EQ(acks.counters().accepted, frames_in->counters().accepted) << "one ack a frame";
  EXPECT_GE(commands - commands_before, 399) << "a command a step, every third frame of the counted 1200";
  EXPECT_GE(commands, 499);
}

}  // namespace
}  // namespace klopfdog

namespace klopfdog {
namespace {

// The body's side too: BodyLink publishing frames and waiting in lockstep for the
// brain's acks, the commands decoded on the way.
TEST(BridgeNoAllocation, BodyLinkLockstepAllocatesNothing) {
  const auto config = core::load_brain_config(test::config_path("natural-training.yaml"));
  const auto url = test::test_url(7723);
  bridge::Channels channels;
  bridge::LcmTransport brain_transport(url);
  bridge::Publisher brain_publisher(brain_transport);
  bridge::LcmBrainSink sink(brain_publisher, channels);
  bridge::BrainNode brain(config, sink);
  std::optional<bridge::Inbox<lcmt_sensor_frame>> frames_in;
  frames_in.emplace(&brain_transport, channels.sensor_frame, [&](const lcmt_sensor_frame& f) {
    brain.on_update(f);
    brain_publisher.publish(channels.brain_heartbeat,
                            brain.heartbeat(frames_in->counters(), 0, lcmt_heartbeat::STATE_RUNNING, ""));
  });
  bridge::LcmTransport body_transport(url);
  long long commands = 0;
  bridge::BodyLink link(body_transport, channels, {[&](const lcmt_action_command&) { ++commands; }, {}});

  hal::SensorUpdate frame;
  frame.sample_count = 4;
  const auto run = [&](int from, int to) {
    for (int n = from; n < to; ++n) {
      frame.utime = n * 32000;
      frame.frame_number = n * 4;
      hal::Stimuli stimuli{};
      stimuli[static_cast<int>(hal::Stimulus::kBackFront)] = n % 60 < 30 ? 1.0 : 0.0;
      stimuli[static_cast<int>(hal::Stimulus::kChin)] = n % 60 >= 6 && n % 60 < 36 ? 1.0 : 0.0;
      link.publish_update(frame, stimuli);
      for (int tries = 0; tries < 1000 && !link.acked(); ++tries) {
        brain_transport.handle(1);
        link.handle(0);
      }
      ASSERT_TRUE(link.acked());
    }
    link.publish_heartbeat(frame.utime, lcmt_heartbeat::STATE_RUNNING, lcmt_heartbeat::WATCHDOG_OK, "");
  };
  run(0, 300);
  // LCM allocates once for each channel name it sees for the first time (its
  // dispatch table): let both instances see the body heartbeat before counting.
  for (int i = 0; i < 50; ++i) {
    brain_transport.handle(1);
    link.handle(0);
  }
  const auto commands_before = commands;
  test::AllocationScope scope;
  run(300, 1500);
  EXPECT_EQ(scope.count(), 0) << "malloc counted: " << test::counts_malloc();
  EXPECT_EQ(commands - commands_before, 400) << "a command a step, every third of the counted 1200 frames";
  EXPECT_EQ(commands, 500);
}

}  // namespace
}  // namespace klopfdog
