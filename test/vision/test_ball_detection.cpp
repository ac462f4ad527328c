// A rendered ball is found where it projects; a ball out of view, hidden behind a
// box or taken away is not found.
#include <gtest/gtest.h>

#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

using klopfdog::hal::BallSighting;
using klopfdog::sim::CameraRenderer;
using klopfdog::sim::CameraScene;
using klopfdog::vision::BallDetector;

namespace {

struct Placement {
  double distance;
  double right_deg;
  double up_deg;
};

BallSighting render_and_detect(const CameraScene& scene) {
  static CameraRenderer renderer;
  static BallDetector detector;
  return detector.detect(renderer.render(scene));
}

}  // namespace

TEST(BallDetection, FindsTheBallWithinThreePixelsOfItsProjection) {
  const Placement placements[] = {{0.25, 0, 0},   {0.25, 15, -10}, {0.25, -15, 10}, {0.5, 0, 0},
                                  {0.5, 22, 14},  {0.5, -22, -14}, {0.5, 20, -15},  {1.0, 0, 0},
                                  {1.0, -25, 18}, {1.0, 25, -18},  {2.0, 0, 0},     {2.0, 10, 5},
                                  {2.0, -26, -8}};
  for (const Placement& where : placements) {
    CameraScene scene = klopfdog::test::level_camera_scene();
    scene.ball.centre =
        klopfdog::test::in_front_of_level_camera(scene, where.distance, where.right_deg, where.up_deg);
    const auto expected = klopfdog::sim::project_to_image(scene, scene.ball.centre);
    ASSERT_TRUE(expected);
    const BallSighting ball = render_and_detect(scene);
    SCOPED_TRACE(testing::Message() << "ball at " << where.distance << " m, " << where.right_deg
                                    << " deg right, " << where.up_deg << " deg up, projected to "
                                    << *expected);
    ASSERT_TRUE(ball.seen);
    EXPECT_NEAR(ball.pixel_x, expected->x, 3.0);
    EXPECT_NEAR(ball.pixel_y, expected->y, 3.0);
    EXPECT_NEAR(ball.x, (expected->x + 0.5) / 208.0, 3.0 / 208.0);
    EXPECT_NEAR(ball.y, (expected->y + 0.5) / 160.0, 3.0 / 160.0);
    // The blob is about the ball's projected disc, stretched off the axis by about
    // 1 / cos^3 of the angle to it (the tessellated sphere is a little smaller).
    const double focal = 104.0 / std::tan(klopfdog::test::degrees_to_radians(56.9 / 2));
    const double tan_right = std::tan(klopfdog::test::degrees_to_radians(where.right_deg));
    const double tan_up = std::tan(klopfdog::test::degrees_to_radians(where.up_deg));
    const double cos_off_axis = 1.0 / std::sqrt(1.0 + tan_right * tan_right + tan_up * tan_up);
    const double disc = std::numbers::pi * std::pow(focal * scene.ball.radius / where.distance, 2.0) /
                        std::pow(cos_off_axis, 3.0);
    EXPECT_NEAR(ball.pixel_count, disc, 0.15 * disc + 6.0);
    EXPECT_DOUBLE_EQ(ball.area, ball.pixel_count / (208.0 * 160.0));
  }
}

TEST(BallDetection, ImageCoordinatesPutTheTopLeftAtTheOrigin) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.6, -20, 12);  // left and up
  const BallSighting ball = render_and_detect(scene);
  ASSERT_TRUE(ball.seen);
  EXPECT_LT(ball.x, 0.3);
  EXPECT_LT(ball.y, 0.3);
}

TEST(BallDetection, ABallOutOfViewIsNotSeen) {
  const Placement outside[] = {{0.5, 40, 0},  {0.5, -40, 0}, {0.5, 0, 35},
                               {1.0, 0, -30}, {0.5, 180, 0}, {0.5, 90, 0}};
  for (const Placement& where : outside) {
    CameraScene scene = klopfdog::test::level_camera_scene();
    scene.ball.centre =
        klopfdog::test::in_front_of_level_camera(scene, where.distance, where.right_deg, where.up_deg);
    if (where.right_deg >= 90) {  // behind or beside the camera
      const double yaw = klopfdog::test::degrees_to_radians(where.right_deg);
      scene.ball.centre = {0.5 * std::cos(yaw), -0.5 * std::sin(yaw), 0.5};
    }
    SCOPED_TRACE(testing::Message() << where.right_deg << " deg right, " << where.up_deg << " deg up");
    EXPECT_FALSE(render_and_detect(scene).seen);
  }
}

TEST(BallDetection, ABallBehindABoxIsNotSeen) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.8, 0, 0);
  ASSERT_TRUE(render_and_detect(scene).seen);
  klopfdog::sim::SceneBox wall;
  wall.centre = klopfdog::test::in_front_of_level_camera(scene, 0.5, 0, 0);
  wall.half_extents = {0.01, 0.2, 0.2};
  scene.boxes.push_back(wall);
  EXPECT_FALSE(render_and_detect(scene).seen);
}

TEST(BallDetection, AHiddenBallIsNotSeen) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.5, 0, 0);
  scene.ball.visible = false;
  EXPECT_FALSE(render_and_detect(scene).seen);
}

TEST(BallDetection, TheFloorAndBoxesAreNotBallColoured) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.camera.forward = {1.0, 0.0, -1.0};  // looking down at the checkered floor
  scene.ball.visible = false;
  klopfdog::sim::SceneBox box;
  box.centre = {0.5, 0.0, 0.05};
  scene.boxes.push_back(box);
  CameraRenderer renderer;
  BallDetector detector;
  for (double light : {0.3, 1.0, 1.5}) {
    scene.light_level = light;
    detector.detect(renderer.render(scene));
    EXPECT_EQ(cv::countNonZero(detector.last_mask()), 0) << "light level " << light;
  }
}
