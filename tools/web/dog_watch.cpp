#include "dog_watch.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/robot/actions.hpp"
#include "klopfdog/robot/hal.hpp"

namespace klopfdog::web {

namespace {

constexpr auto kFramePeriod = std::chrono::milliseconds(64);  // about 15 states a second

nlohmann::json names(const std::vector<std::string>& list) { return nlohmann::json(list); }

}  // namespace

// What is heard of the dog, and the inboxes that hear it (used on the watch's thread only).
struct DogWatch::Ears {
  Ears(const std::string& url, const std::string& dog, std::atomic<long long>& dropped)
      : transport(url),
        channels(dog),
        dog_name(dog),
        frames(
            &transport, channels.sensor_frame,
            [this](const lcmt_sensor_frame& f) { frame = f, heard = true; },
            [&dropped](const char*) { ++dropped; }, "klopfdog web"),
        states(
            &transport, channels.brain_state, [this](const lcmt_brain_state& s) { brain = s; },
            [&dropped](const char*) { ++dropped; }, "klopfdog web"),
        pictures(
            &transport, channels.camera_image,
            [this](const lcmt_camera_image& p) { picture.assign(p.data.begin(), p.data.end()); },
            [&dropped](const char*) { ++dropped; }, "klopfdog web") {}

  std::shared_ptr<LiveFrame> live_frame();

  bridge::LcmTransport transport;
  bridge::Channels channels;
  std::string dog_name;
  lcmt_sensor_frame frame{};
  lcmt_brain_state brain{};
  std::vector<unsigned char> picture;
  bool heard = false;
  bridge::Inbox<lcmt_sensor_frame> frames;
  bridge::Inbox<lcmt_brain_state> states;
  bridge::Inbox<lcmt_camera_image> pictures;
};

// The state in the participant's page's terms, so the same page draws either.
std::shared_ptr<LiveFrame> DogWatch::Ears::live_frame() {
  nlohmann::json state{{"t", "state"},
                       {"time_s", static_cast<double>(frame.utime) * 1e-6},
                       {"step", "watch"},
                       {"title", "Watching " + dog_name},
                       {"instruction", ""},
                       {"buttons", nlohmann::json::array()},
                       {"message", ""},
                       {"goal", ""},
                       {"set", ""},
                       {"dog", dog_name},
                       {"action", actions::action_name(static_cast<actions::Action>(frame.action))},
                       {"posture", hal::posture_name(static_cast<hal::Posture>(frame.posture))}};
  auto& stimuli = state["stimuli"];
  for (int s = 0; s < 8; ++s) stimuli[frame.stimulus_names[s]] = frame.stimuli[s];
  const auto inputs = static_cast<std::size_t>(brain.num_inputs),
             neurons = static_cast<std::size_t>(brain.num_neurons);
  state["inputs"] =
      names(std::vector<std::string>(brain.input_names.begin(), brain.input_names.begin() + inputs));
  state["actions"] =
      names(std::vector<std::string>(brain.action_names.begin(), brain.action_names.begin() + neurons));
  auto weights = nlohmann::json::array();
  for (std::size_t n = 0; n < neurons; ++n)
    weights.push_back(std::vector<double>(brain.net_weight[n].begin(), brain.net_weight[n].begin() + inputs));
  state["weights"] = weights;
  state["activity"] = std::vector<double>(brain.activity.begin(), brain.activity.begin() + neurons);
  auto live = std::make_shared<LiveFrame>();
  live->state_json = state.dump();
  live->camera_jpeg.swap(picture);  // each picture is sent once
  return live;
}

DogWatch::DogWatch(const std::string& lcm_url, const std::string& dog, FrameSink sink)
    : ears_(std::make_unique<Ears>(lcm_url, dog, dropped_)) {
  thread_ = std::thread([this, sink = std::move(sink)] {
    auto next = std::chrono::steady_clock::now() + kFramePeriod;
    while (!stop_) {
      ears_->transport.handle(10);
      if (std::chrono::steady_clock::now() < next || !ears_->heard) continue;
      next = std::chrono::steady_clock::now() + kFramePeriod;
      sink(ears_->live_frame());
    }
  });
}

DogWatch::~DogWatch() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace klopfdog::web
