// Ball-colour calibration on rendered frames under several room lights.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

using klopfdog::sim::CameraRenderer;
using klopfdog::sim::CameraScene;
using klopfdog::vision::BallColourRange;
using klopfdog::vision::BallDetector;
using klopfdog::vision::calibrate_ball_colour;
using klopfdog::vision::CalibrationError;

namespace {

const double kLightLevels[] = {0.4, 0.6, 0.8, 1.0, 1.3};

CameraScene ball_scene(double light_level) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.5, 8, -5);
  scene.light_level = light_level;
  return scene;
}

void expect_found_where_projected(const cv::Mat& frame, const BallColourRange& range,
                                  const CameraScene& scene) {
  BallDetector detector(range);
  const auto ball = detector.detect(frame);
  const auto expected = klopfdog::sim::project_to_image(scene, scene.ball.centre);
  ASSERT_TRUE(ball.seen);
  EXPECT_NEAR(ball.pixel_x, expected->x, 3.0);
  EXPECT_NEAR(ball.pixel_y, expected->y, 3.0);
}

}  // namespace

TEST(BallCalibration, ARangeFittedUnderEachLightFindsTheBallThere) {
  CameraRenderer renderer;
  for (double light : kLightLevels) {
    SCOPED_TRACE(testing::Message() << "light level " << light);
    const CameraScene scene = ball_scene(light);
    const cv::Mat frame = renderer.render(scene).clone();
    const BallColourRange range = calibrate_ball_colour(frame);
    EXPECT_GT(range.cr_min, 128) << "grey stays out of the range";
    expect_found_where_projected(frame, range, scene);
  }
}

// A range fitted in the normal room still finds the ball in a brighter one and in
// one a fifth darker; in a room 40 % darker it still sees the ball, but its shaded
// underside falls out of the range and the centroid moves up: calibrate there.
TEST(BallCalibration, ARangeFittedInTheNormalRoomHoldsFromDimToBright) {
  CameraRenderer renderer;
  const BallColourRange range = calibrate_ball_colour(renderer.render(ball_scene(1.0)).clone());
  for (double light : {0.8, 1.0, 1.3}) {
    SCOPED_TRACE(testing::Message() << "light level " << light);
    const CameraScene scene = ball_scene(light);
    expect_found_where_projected(renderer.render(scene), range, scene);
  }
  BallDetector detector(range);
  EXPECT_TRUE(detector.detect(renderer.render(ball_scene(0.6))).seen);
}

TEST(BallCalibration, TheRegionHintLimitsTheSearch) {
  CameraRenderer renderer;
  const CameraScene scene = ball_scene(1.0);
  const cv::Mat frame = renderer.render(scene).clone();
  const auto centre = klopfdog::sim::project_to_image(scene, scene.ball.centre);
  const cv::Rect around_ball(static_cast<int>(centre->x) - 20, static_cast<int>(centre->y) - 20, 40, 40);
  EXPECT_NO_THROW(calibrate_ball_colour(frame, around_ball));
  const cv::Rect elsewhere(0, 0, 30, 30);
  EXPECT_THROW(calibrate_ball_colour(frame, elsewhere), CalibrationError);
  EXPECT_THROW(calibrate_ball_colour(frame, cv::Rect(500, 500, 10, 10)), CalibrationError);
}

TEST(BallCalibration, RefusesAFrameWithNoBall) {
  CameraRenderer renderer;
  for (double light : kLightLevels) {
    CameraScene scene = ball_scene(light);
    scene.ball.visible = false;
    EXPECT_THROW(calibrate_ball_colour(renderer.render(scene).clone()), CalibrationError)
        << "light level " << light;
  }
  EXPECT_THROW(calibrate_ball_colour(cv::Mat()), CalibrationError);
}

TEST(BallCalibrationFile, SavesAndLoadsTheBallSectionKeepingOthers) {
  const std::string path = testing::TempDir() + "klopfdog_ball_calibration.yaml";
  {
    std::ofstream out(path);
    out << "touch: {head_on: 9}\nball: {cr: [1, 2], cb: [3, 4]}\n";
  }
  const BallColourRange range{151, 221, 118, 187, 20};
  klopfdog::vision::save_ball_calibration(path, range);
  EXPECT_EQ(klopfdog::vision::load_ball_calibration(path), range);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("head_on: 9"), std::string::npos) << text;
  EXPECT_NE(text.find("cr: [151, 221]"), std::string::npos) << text;
  std::remove(path.c_str());
}

TEST(BallCalibrationFile, RejectsAMalformedSection) {
  const std::string path = testing::TempDir() + "klopfdog_bad_ball_calibration.yaml";
  for (const char* text : {"ball: {cr: [200, 100], cb: [120, 190]}\n", "ball: {cr: [150], cb: [120, 190]}\n",
                           "ball: {cr: [150, 230], cb: [a, b]}\n", "touch: {}\n"}) {
    std::ofstream(path) << text;
    EXPECT_THROW(klopfdog::vision::load_ball_calibration(path), CalibrationError) << text;
  }
  std::remove(path.c_str());
  EXPECT_THROW(klopfdog::vision::load_ball_calibration(path), CalibrationError) << "a missing file";
}
