// Any dog on the LCM channels, watched from a web page: a simulated body, a real ERS-7
// behind `klopfdog body --backend ers7`, or another web session. Its sensor frames,
// brain states and camera pictures (CAMERA_IMAGE) are heard on a thread of its own and
// sent on as the same state and pictures a participant's page gets (docs/web.md).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "participant_session.hpp"

namespace klopfdog::web {

class DogWatch {
 public:
  using FrameSink = std::function<void(std::shared_ptr<const LiveFrame>)>;

  // Subscribes to `dog`'s channels on `lcm_url` (throws when LCM cannot start);
  // `sink` is called on the watch's thread, at most 15 times a second.
  DogWatch(const std::string& lcm_url, const std::string& dog, FrameSink sink);
  ~DogWatch();
  DogWatch(const DogWatch&) = delete;
  DogWatch& operator=(const DogWatch&) = delete;

  long long dropped() const { return dropped_; }  // malformed or invalid messages

 private:
  struct Ears;
  std::unique_ptr<Ears> ears_;
  std::atomic<bool> stop_{false};
  std::atomic<long long> dropped_{0};
  std::thread thread_;
};

}  // namespace klopfdog::web
