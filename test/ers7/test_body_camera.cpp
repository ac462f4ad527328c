// klopfdog body puts the dog's camera on CAMERA_IMAGE for people watching it (klopfdog
// web's watch page, lcm-logger): the simulated dog's and, through the link, the real
// dog's (here the emulated one). Each picture is a whole JPEG of the camera's size.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "../bridge/lcm_test_support.hpp"
#include "klopfdog/lcmt_camera_image.hpp"
#include "piped_child.hpp"

using namespace klopfdog;
using namespace std::chrono_literals;

namespace {

std::string bin(const char* name) { return std::string(KLOPFDOG_BIN_DIR) + "/" + name; }

// Hears a dog's pictures; `bad` counts those that are not a whole JPEG of the stated size.
class PictureWatcher : public test::BodyWatcher {
 public:
  explicit PictureWatcher(const std::string& url)
      : BodyWatcher(url),
        pictures_(&transport(), channels().camera_image, [this](const lcmt_camera_image& p) {
          ++count;
          width = p.width;
          height = p.height;
          const bool whole = p.size >= 4 && p.data[p.size - 2] == 0xFF && p.data[p.size - 1] == 0xD9;
          if (!whole) ++bad;
        }) {}
  int count = 0, bad = 0, width = 0, height = 0;

 private:
  bridge::Inbox<lcmt_camera_image> pictures_;
};

}  // namespace

TEST(BodyCamera, TheSimulatedDogsPicturesAreOnTheChannel) {
  const auto url = test::test_url(7745);
  PictureWatcher watcher(url);
  test::Child body({bin("klopfdog-body"), "--backend", "sim", "--pace", "wall", "--lcm-url", url});
  ASSERT_TRUE(body.started());
  ASSERT_TRUE(watcher.wait_for([&] { return watcher.count >= 5; }, 10s)) << "pictures: " << watcher.count;
  EXPECT_EQ(watcher.bad, 0);
  EXPECT_EQ(watcher.width, ers7::kCameraWidth);
  EXPECT_EQ(watcher.height, ers7::kCameraHeight);
}

TEST(BodyCamera, NoCameraNoPictures) {
  const auto url = test::test_url(7746);
  PictureWatcher watcher(url);
  test::Child body(
      {bin("klopfdog-body"), "--backend", "sim", "--pace", "wall", "--no-camera", "--lcm-url", url});
  ASSERT_TRUE(body.started());
  ASSERT_TRUE(
      watcher.wait_for([&] { return watcher.frame().has_value() && watcher.body_time_s() > 2.0; }, 10s));
  EXPECT_EQ(watcher.count, 0) << "--no-camera publishes no pictures";
}

TEST(BodyCamera, TheRealDogsPicturesComeThroughTheLink) {
  const auto dir = test::temp_dir("body-camera");
  const std::string key_file = (dir / "link.key").string();
  std::ofstream(key_file) << "# test key\n00112233445566778899aabbccddeeff0123456789abcdef0123456789abcdef\n";
  const auto url = test::test_url(7747);
  test::PipedChild emulator({bin("klopfdog-ers7-emulator"), "--port", "0", "--key-file", key_file});
  ASSERT_TRUE(emulator.started());
  const auto port = emulator.wait_for(std::regex(R"(listening on 127\.0\.0\.1:(\d+))"), 10s);
  ASSERT_TRUE(port.has_value());
  PictureWatcher watcher(url);
  test::Child body({bin("klopfdog-body"), "--backend", "ers7", "--robot", "127.0.0.1:" + *port, "--key-file",
                    key_file, "--lcm-url", url});
  ASSERT_TRUE(body.started());
  ASSERT_TRUE(watcher.wait_for([&] { return watcher.count >= 5; }, 15s)) << "pictures: " << watcher.count;
  EXPECT_EQ(watcher.bad, 0);
  EXPECT_EQ(watcher.width, ers7::kCameraWidth / 2) << "the link's default scale halves the picture";
  EXPECT_EQ(watcher.height, ers7::kCameraHeight / 2 - 1)
      << "a layer's last row is the frame's tag data, not pixels";
}
