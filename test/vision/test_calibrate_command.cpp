// `klopfdog calibrate-ball` on PNG files written here: a frame with the ball gives a
// YAML range; one without gives exit code 2 and says why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

namespace {

struct CommandRun {
  int exit_code;
  std::string output;
};

CommandRun run_calibrate_ball(const std::string& arguments) {
  const std::string command =
      std::string(KLOPFDOG_BIN_DIR) + "/klopfdog calibrate-ball " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  CommandRun result{-1, ""};
  char buffer[256];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string write_frame(const std::string& name, bool with_ball) {
  klopfdog::sim::CameraRenderer renderer;
  klopfdog::sim::CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.5, 5, -5);
  scene.ball.visible = with_ball;
  const std::string path = testing::TempDir() + name;
  EXPECT_TRUE(cv::imwrite(path, renderer.render(scene)));
  return path;
}

}  // namespace

TEST(CalibrateBallCommand, WritesTheBallSectionForAFrameWithTheBall) {
  const std::string image = write_frame("klopfdog_ball.png", true);
  const std::string yaml = testing::TempDir() + "klopfdog_ball_command.yaml";
  std::remove(yaml.c_str());
  const CommandRun result = run_calibrate_ball(image + " --out " + yaml);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto range = klopfdog::vision::load_ball_calibration(yaml);
  EXPECT_GT(range.cr_min, 128);
  EXPECT_LT(range.cr_min, range.cr_max);
  EXPECT_LT(range.cb_min, range.cb_max);
  EXPECT_GE(range.min_pixels, 1);
  std::remove(yaml.c_str());
  std::remove(image.c_str());
}

TEST(CalibrateBallCommand, RefusesAFrameWithoutABallWithExitCodeTwo) {
  const std::string image = write_frame("klopfdog_no_ball.png", false);
  const std::string yaml = testing::TempDir() + "klopfdog_no_ball.yaml";
  std::remove(yaml.c_str());
  const CommandRun result = run_calibrate_ball(image + " --out " + yaml);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no pink ball"), std::string::npos) << result.output;
  EXPECT_FALSE(std::ifstream(yaml).good()) << "nothing is written";
  std::remove(image.c_str());
}

TEST(CalibrateBallCommand, RefusesAMissingImageAndBadArguments) {
  EXPECT_EQ(run_calibrate_ball("/nonexistent/frame.png").exit_code, 2);
  EXPECT_EQ(run_calibrate_ball("").exit_code, 2);
  EXPECT_EQ(run_calibrate_ball("a.png --region 1,2").exit_code, 2);
}
