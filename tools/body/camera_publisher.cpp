#include "camera_publisher.hpp"

#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "klopfdog/bridge/channels.hpp"
#include "klopfdog/bridge/publisher.hpp"
#include "klopfdog/bridge/transport.hpp"
#include "klopfdog/bridge/validate.hpp"

namespace klopfdog::body {

// The encoder thread's own LCM instance: LCM is not to be shared between threads.
struct CameraPublisher::Wire {
  Wire(const std::string& url, const std::string& dog) : transport(url), publisher(transport), channels(dog) {
    bridge::prepare(message);
    message.format = "jpeg";
  }
  bridge::LcmTransport transport;
  bridge::Publisher publisher;
  bridge::Channels channels;
  lcmt_camera_image message;
  std::vector<unsigned char> jpeg;
};

CameraPublisher::CameraPublisher(const std::string& lcm_url, const std::string& dog, double per_second)
    : wire_(std::make_unique<Wire>(lcm_url, dog)),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / per_second))) {
  thread_ = std::thread([this] {
    for (;;) {
      ready_.acquire();
      if (stop_) return;
      encode_and_publish();
      busy_ = false;
    }
  });
}

CameraPublisher::~CameraPublisher() {
  stop_ = true;
  ready_.release();
  thread_.join();
}

bool CameraPublisher::due() const noexcept { return !busy_ && std::chrono::steady_clock::now() >= next_; }

void CameraPublisher::offer(std::int64_t utime, const cv::Mat& bgr) noexcept {
  if (bgr.empty() || bgr.type() != CV_8UC3 || !due()) return;
  next_ = std::chrono::steady_clock::now() + period_;
  try {
    bgr.copyTo(picture_);  // reuses picture_'s buffer when the size is the same
  } catch (const cv::Exception&) {
    return;
  }
  utime_ = utime;
  busy_ = true;
  ready_.release();
}

// Quality 70: a 208 x 160 picture is some 6 KB, well inside the type's 60 000 bytes.
void CameraPublisher::encode_and_publish() {
  auto& w = *wire_;
  try {
    if (!cv::imencode(".jpg", picture_, w.jpeg, {cv::IMWRITE_JPEG_QUALITY, 70})) return;
  } catch (const cv::Exception&) {
    return;
  }
  if (w.jpeg.size() < 4 || w.jpeg.size() > static_cast<std::size_t>(bridge::kCameraImageMaxBytes)) return;
  w.message.utime = utime_;
  w.message.width = static_cast<std::int16_t>(picture_.cols);
  w.message.height = static_cast<std::int16_t>(picture_.rows);
  w.message.data.assign(w.jpeg.begin(), w.jpeg.end());
  w.message.size = static_cast<std::int32_t>(w.jpeg.size());
  if (w.publisher.publish(w.channels.camera_image, w.message)) ++published_;
}

}  // namespace klopfdog::body
