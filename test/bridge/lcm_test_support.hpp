// Helpers for the bridge tests: a scripted body that talks to a brain over real
// LCM in lockstep, sensor frames with given stimuli, and child processes.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/inbox.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/robot/stimuli.hpp"

extern char** environ;

namespace klopfdog::test {

// Each test talks on its own port so that tests running in parallel never hear each other.
inline std::string test_url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir =
      std::filesystem::temp_directory_path() / ("klopfdog-bridge-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline lcmt_sensor_frame make_frame(std::int64_t utime, std::int64_t frame_number,
                                    const hal::Stimuli& stimuli = {}) {
  lcmt_sensor_frame frame;
  bridge::prepare(frame);
  frame.utime = utime;
  frame.frame_number = frame_number;
  frame.sample_count = 4;
  for (auto& sample : frame.samples) {
    sample.chest_distance = 0.9;
    sample.head_near_distance = 0.5;
    sample.head_far_distance = 1.5;
    sample.accelerometer[2] = 9.81;
  }
  for (int i = 0; i < hal::kStimulusCount; ++i) frame.stimuli[i] = stimuli[static_cast<std::size_t>(i)];
  return frame;
}

inline int stimulus(const char* name) {
  for (int i = 0; i < hal::kStimulusCount; ++i) {
    if (hal::kStimulusNames[static_cast<std::size_t>(i)] == name) return i;
  }
  ADD_FAILURE() << "no stimulus " << name;
  return 0;
}

// A child process, killed at the end of the test if still running.
class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Child() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  bool started() const { return pid_ > 0; }
  bool running() {
    if (status_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) status_ = status;
    return !status_;
  }
  void signal(int number) { ::kill(pid_, number); }
  // The exit code, or 128 + signal.
  int wait() {
    if (!status_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      status_ = status;
    }
    return WIFEXITED(*status_) ? WEXITSTATUS(*status_) : 128 + WTERMSIG(*status_);
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Runs a command to the end; returns its exit code and what it wrote (stdout and stderr).
inline int run_command(const std::string& command, std::string* output) {
  std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  std::string text;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) text += buffer.data();
  const int status = ::pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string brain_binary() { return std::string(KLOPFDOG_BIN_DIR) + "/klopfdog-brain"; }
inline std::string config_path(const char* name) { return std::string(KLOPFDOG_CONFIG_DIR) + "/" + name; }

// A test's eyes on a running body over LCM: its latest sensor frame, and waiting for
// a condition while LCM is handled. Tests add inboxes of their own on transport().
class BodyWatcher {
 public:
  explicit BodyWatcher(const std::string& url, const std::string& dog = "")
      : channels_(dog),
        transport_(url),
        publisher_(transport_),
        frames_(&transport_, channels_.sensor_frame, [this](const lcmt_sensor_frame& f) { frame_ = f; }) {}
  virtual ~BodyWatcher() = default;
  BodyWatcher(const BodyWatcher&) = delete;
  BodyWatcher& operator=(const BodyWatcher&) = delete;

  bool wait_for(const std::function<bool()>& done,
                std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      transport_.handle(5);
    }
    return true;
  }
  void pass(std::chrono::milliseconds how_long) {
    wait_for([] { return false; }, how_long);
  }

  const std::optional<lcmt_sensor_frame>& frame() const { return frame_; }
  std::int8_t posture() const { return frame_ ? frame_->posture : -1; }
  std::int8_t action() const { return frame_ ? frame_->action : -1; }
  double body_time_s() const { return frame_ ? static_cast<double>(frame_->utime) * 1e-6 : -1.0; }
  const bridge::Channels& channels() const { return channels_; }

 protected:
  bridge::LcmTransport& transport() { return transport_; }
  bridge::Publisher& publisher() { return publisher_; }

 private:
  bridge::Channels channels_;
  bridge::LcmTransport transport_;
  bridge::Publisher publisher_;
  std::optional<lcmt_sensor_frame> frame_;
  bridge::Inbox<lcmt_sensor_frame> frames_;
};

// The body's side of the bridge, scripted: publishes frames and waits for each ack.
class ScriptedBody {
 public:
  explicit ScriptedBody(const std::string& url, const std::string& dog = "")
      : channels_(dog),
        transport_(url),
        publisher_(transport_),
        heartbeats_(&transport_, channels_.brain_heartbeat,
                    [this](const lcmt_heartbeat& m) { heartbeat_ = m; }),
        commands_(&transport_, channels_.action_command,
                  [this](const lcmt_action_command& m) { commands.push_back(m); }),
        states_(&transport_, channels_.brain_state,
                [this](const lcmt_brain_state& m) { states.push_back(m); }),
        events_(&transport_, channels_.stimulus_event,
                [this](const lcmt_stimulus_event& m) { events.push_back(m); }) {}

  // Waits until the brain has said anything at all (it is subscribed by then).
  bool wait_for_brain(std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
    return wait_until([this] { return heartbeat_.has_value(); }, timeout);
  }

  // Publishes a frame and waits for the brain's ack of exactly that frame.
  bool step(const lcmt_sensor_frame& frame, std::chrono::milliseconds timeout = std::chrono::seconds(3)) {
    publisher_.publish(channels_.sensor_frame, frame);
    return wait_until([&] { return acked(frame); }, timeout);
  }
  void publish_raw(const void* data, std::size_t size) {
    lcm_publish(transport_.lcm(), channels_.sensor_frame.c_str(), data, static_cast<unsigned>(size));
  }
  template <class Message>
  void publish_on_sensor_channel(const Message& message) {
    publisher_.publish(channels_.sensor_frame, message);
  }

  template <class Predicate>
  bool wait_until(Predicate done, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      transport_.handle(10);
    }
    return true;
  }
  void drain(std::chrono::milliseconds how_long) {
    const auto until = std::chrono::steady_clock::now() + how_long;
    while (std::chrono::steady_clock::now() < until) transport_.handle(10);
  }

  const std::optional<lcmt_heartbeat>& heartbeat() const { return heartbeat_; }
  const bridge::Channels& channels() const { return channels_; }

  std::vector<lcmt_action_command> commands;
  std::vector<lcmt_brain_state> states;
  std::vector<lcmt_stimulus_event> events;

 private:
  bool acked(const lcmt_sensor_frame& frame) const {
    return heartbeat_ && heartbeat_->last_frame_number == frame.frame_number &&
           heartbeat_->utime == frame.utime;
  }

  bridge::Channels channels_;
  bridge::LcmTransport transport_;
  bridge::Publisher publisher_;
  std::optional<lcmt_heartbeat> heartbeat_;
  bridge::Inbox<lcmt_heartbeat> heartbeats_;
  bridge::Inbox<lcmt_action_command> commands_;
  bridge::Inbox<lcmt_brain_state> states_;
  bridge::Inbox<lcmt_stimulus_event> events_;
};

// A person's session, as sensor frames every 32 ms: presses of one input, each
// followed `lead_s` later by a US, and probes of the input alone.
class Session {
 public:
  static constexpr std::int64_t kFrameUs = 32000;

  explicit Session(std::int64_t start_utime = 0, std::int64_t start_frame = 0)
      : utime_(start_utime), frame_number_(start_frame) {}

  // Appends `seconds` of frames with these stimuli held on from `on_from_s` to `on_until_s`.
  struct Hold {
    int stimulus;
    double from_s, until_s;
  };
  void add(double seconds, const std::vector<Hold>& holds) {
    const std::int64_t start = utime_;
    for (; utime_ < start + static_cast<std::int64_t>(seconds * 1e6);
         utime_ += kFrameUs, frame_number_ += 4) {
      hal::Stimuli stimuli{};
      const double t = static_cast<double>(utime_ - start) / 1e6;
      for (const auto& h : holds) {
        if (t >= h.from_s && t < h.until_s) stimuli[static_cast<std::size_t>(h.stimulus)] = 1.0;
      }
      frames.push_back(make_frame(utime_, frame_number_, stimuli));
    }
  }
  void pairing(int cs, int us, double lead_s) { add(3.0, {{cs, 0.0, 1.2}, {us, lead_s, lead_s + 1.0}}); }
  void probe(int cs) { add(3.0, {{cs, 0.0, 1.0}}); }

  std::vector<lcmt_sensor_frame> frames;

 private:
  std::int64_t utime_;
  std::int64_t frame_number_;
};

}  // namespace klopfdog::test
