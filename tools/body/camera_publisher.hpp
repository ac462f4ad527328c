// The dog's camera on LCM for people watching it (CAMERA_IMAGE, lcmt_camera_image): a
// picture now and then, JPEG-encoded and published on a thread of its own, so the body's
// loop and the robot link's thread only copy a picture into a buffer kept for it.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <semaphore>
#include <string>
#include <thread>

namespace klopfdog::body {

class CameraPublisher {
 public:
  // Publishes on `dog`'s CAMERA_IMAGE over `lcm_url`, at most `per_second` pictures a second.
  CameraPublisher(const std::string& lcm_url, const std::string& dog, double per_second);
  ~CameraPublisher();
  CameraPublisher(const CameraPublisher&) = delete;
  CameraPublisher& operator=(const CameraPublisher&) = delete;

  // Offers a BGR picture taken at the body's `utime`. It is taken when one is due and the
  // encoder is free, else ignored. Never blocks and, after the first picture of a size,
  // does not allocate. One caller thread at a time.
  void offer(std::int64_t utime, const cv::Mat& bgr) noexcept;
  bool due() const noexcept;  // whether offer() would take a picture now
  long long published() const noexcept { return published_; }

 private:
  void encode_and_publish();
  struct Wire;
  std::unique_ptr<Wire> wire_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_{};
  cv::Mat picture_;
  std::int64_t utime_ = 0;
  std::atomic<bool> busy_{false}, stop_{false};
  std::atomic<long long> published_{0};
  std::binary_semaphore ready_{0};
  std::thread thread_;
};

}  // namespace klopfdog::body
