// The emulated dog (the on-robot objects on the host stand-in, the ODE dog behind them)
// in a thread of its own, paced to the wall clock like the real robot and the
// emulator: one 32 ms cycle per 32 ms, the network served in between. Tests look at it
// through with(), and read the motion transitions it records each cycle.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

// The PC's side first, then the dog's (the SDK's headers).
#include "robot_client.hpp"

#include "../support/sdk_after_sockets.hpp"

#include "../openr/emulated_dog.hpp"

namespace klopfdog::test {

struct MotionMark {
  std::chrono::steady_clock::time_point at;
  bool walking;
  actions::Action action;
};

inline openr::LinkConfig link_config_with(const std::vector<std::uint8_t>& key, int camera_fps = 8,
                                          int scale = 2) {
  openr::LinkConfig config = openr::default_link_config();
  std::copy(key.begin(), key.end(), config.key);
  config.key_size = static_cast<int>(key.size());
  config.camera_fps = camera_fps;
  config.camera_scale = scale;
  for (std::size_t i = 0; i < sizeof config.nonce_seed; ++i) {
    config.nonce_seed[i] =
        static_cast<std::uint8_t>(std::chrono::steady_clock::now().time_since_epoch().count() >> (i % 8));
  }
  return config;
}

class WallDog {
 public:
  using Clock = std::chrono::steady_clock;

  explicit WallDog(const std::vector<std::uint8_t>& key, bool camera = false) {
    KlopfBody::use_link_config(link_config_with(key));
    EmulatedDogOptions options;
    options.camera = camera;
    dog_ = std::make_unique<EmulatedDog>(options);
    dog_->runtime.poll_network(0);
    port_ = dog_->runtime.bound_port(openr::kLinkPort);
    thread_ = std::thread([this] { run(); });
  }
  ~WallDog() {
    running_ = false;
    thread_.join();
  }
  int port() const { return port_; }

  template <class F>
  auto with(F f) {
    std::lock_guard lock(mutex_);
    return f(*dog_);
  }
  std::vector<MotionMark> marks() {
    std::lock_guard lock(mutex_);
    return marks_;
  }
  bool wait_until(const std::function<bool(EmulatedDog&)>& done, std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (with(done)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

 private:
  void run() {
    auto next = Clock::now();
    while (running_) {
      {
        std::lock_guard lock(mutex_);
        dog_->runtime.cycle();
        record();
      }
      next += std::chrono::milliseconds(ers7::kSensorUpdateMs);
      while (running_ && Clock::now() + std::chrono::milliseconds(1) < next) {
        std::lock_guard lock(mutex_);
        dog_->runtime.poll_network(1);
      }
      std::this_thread::sleep_until(next);
    }
  }
  void record() {
    const bool walking = dog_->body->executor().motion().walking();
    const actions::Action action = dog_->body->executor().current();
    if (marks_.empty() || marks_.back().walking != walking || marks_.back().action != action) {
      marks_.push_back({Clock::now(), walking, action});
    }
  }

  std::unique_ptr<EmulatedDog> dog_;
  int port_ = -1;
  std::mutex mutex_;
  std::vector<MotionMark> marks_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace klopfdog::test
