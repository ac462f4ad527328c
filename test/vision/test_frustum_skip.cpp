// The skip rule is conservative: whenever ball_may_be_visible says no, a real render
// shows not one pixel of ball colour, so skipping the render changes no answer.
#include <gtest/gtest.h>

#include <random>

#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

using klopfdog::sim::CameraScene;
using klopfdog::sim::Vec3;

namespace {

// A random camera on the floor's patch, at a dog's head height, looking anywhere up
// to 60 degrees above or below the horizon.
CameraScene random_camera(std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  CameraScene scene;
  const double yaw = 2.0 * std::numbers::pi * unit(random);
  const double pitch = klopfdog::test::degrees_to_radians(-60.0 + 120.0 * unit(random));
  scene.camera.position = {-1.0 + 2.0 * unit(random), -1.0 + 2.0 * unit(random), 0.05 + 0.35 * unit(random)};
  scene.camera.forward = {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
  scene.camera.up = {-std::sin(pitch) * std::cos(yaw), -std::sin(pitch) * std::sin(yaw), std::cos(pitch)};
  scene.light_level = 0.6 + 0.8 * unit(random);
  return scene;
}

// Half the balls lie just around the frustum's edge, where a wrong rule would show.
Vec3 random_ball_centre(const CameraScene& scene, double radius, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vec3& eye = scene.camera.position;
  if (unit(random) < 0.5) return {eye.x - 1.5 + 3.0 * unit(random), eye.y - 1.5 + 3.0 * unit(random), radius};
  const double distance = 0.05 + 1.5 * unit(random);
  const double angular_radius = std::asin(std::min(1.0, radius / distance)) * 180.0 / std::numbers::pi;
  const bool horizontal_edge = unit(random) < 0.5;
  const double edge = (horizontal_edge ? 56.9 : 45.2) / 2.0 + angular_radius - 3.0 + 6.0 * unit(random);
  const double across = -20.0 + 40.0 * unit(random);
  const double sign = unit(random) < 0.5 ? -1.0 : 1.0;
  // Direction in camera terms, then into the world through the camera's frame.
  const double right =
      std::tan(klopfdog::test::degrees_to_radians(horizontal_edge ? sign * edge : across * 0.5));
  const double up =
      std::tan(klopfdog::test::degrees_to_radians(horizontal_edge ? across * 0.5 : sign * edge));
  const Vec3& f = scene.camera.forward;
  const Vec3& u = scene.camera.up;
  const Vec3 r{f.y * u.z - f.z * u.y, f.z * u.x - f.x * u.z, f.x * u.y - f.y * u.x};
  const double norm = std::sqrt(1.0 + right * right + up * up);
  const double s = distance / norm;
  return {eye.x + s * (f.x + right * r.x + up * u.x), eye.y + s * (f.y + right * r.y + up * u.y),
          eye.z + s * (f.z + right * r.z + up * u.z)};
}

}  // namespace

TEST(FrustumSkip, NeverSkipsAFrameThatShowsTheBall) {
  klopfdog::sim::CameraRenderer renderer;
  klopfdog::vision::BallDetector detector;
  std::mt19937 random(2004);
  int skipped = 0, rendered_and_seen = 0;
  constexpr int kPoses = 1500;
  for (int pose = 0; pose < kPoses; ++pose) {
    CameraScene scene = random_camera(random);
    scene.ball.radius = 0.02 + 0.03 * std::uniform_real_distribution<double>(0.0, 1.0)(random);
    scene.ball.centre = random_ball_centre(scene, scene.ball.radius, random);
    const bool may_be_visible = klopfdog::sim::ball_may_be_visible(scene);
    const auto ball = detector.detect(renderer.render(scene));
    if (may_be_visible) {
      rendered_and_seen += ball.seen;
      continue;
    }
    ++skipped;
    ASSERT_EQ(cv::countNonZero(detector.last_mask()), 0)
        << "pose " << pose << ": the skip rule hid a visible ball";
    ASSERT_FALSE(ball.seen);
  }
  // The test means something only if both kinds of frame occur often.
  EXPECT_GT(skipped, kPoses / 4);
  EXPECT_GT(rendered_and_seen, kPoses / 10);
  RecordProperty("skipped", skipped);
}

// Rendering and detecting only the ball's region gives exactly the answer of a full
// render and a full-image detection, for balls anywhere in view, partly in view or
// behind boxes. The region renderer has drawn other scenes before, so stale pixels
// outside the region would show if the detector looked there.
TEST(BallRegion, RegionRenderAndDetectionGiveTheFullFramesAnswer) {
  klopfdog::sim::CameraRenderer full_renderer;
  klopfdog::sim::CameraRenderer region_renderer;
  klopfdog::vision::BallDetector full_detector;
  klopfdog::vision::BallDetector region_detector;
  std::mt19937 random(1988);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int seen = 0, partial = 0;
  constexpr int kPoses = 1500;
  for (int pose = 0; pose < kPoses; ++pose) {
    CameraScene scene = random_camera(random);
    scene.ball.radius = 0.02 + 0.03 * unit(random);
    scene.ball.centre = random_ball_centre(scene, scene.ball.radius, random);
    if (unit(random) < 0.3) {  // a box between the camera and the ball, hiding part of it or all
      klopfdog::sim::SceneBox box;
      const auto& e = scene.camera.position;
      const auto& b = scene.ball.centre;
      const double t = 0.3 + 0.4 * unit(random);
      box.centre = {e.x + t * (b.x - e.x) + 0.03 * (unit(random) - 0.5), e.y + t * (b.y - e.y),
                    e.z + t * (b.z - e.z)};
      box.half_extents = {0.02, 0.02, 0.02};
      scene.boxes.push_back(box);
    }
    const auto full = full_detector.detect(full_renderer.render(scene));
    const auto region = klopfdog::sim::ball_image_region(scene);
    if (!region) {
      ASSERT_FALSE(full.seen) << "pose " << pose;
      continue;
    }
    const auto part = region_detector.detect(region_renderer.render_region(scene, *region), *region);
    ASSERT_EQ(part.seen, full.seen) << "pose " << pose;
    ASSERT_EQ(part.pixel_count, full.pixel_count) << "pose " << pose;
    ASSERT_EQ(part.pixel_x, full.pixel_x) << "pose " << pose;
    ASSERT_EQ(part.pixel_y, full.pixel_y) << "pose " << pose;
    ASSERT_EQ(part.area, full.area) << "pose " << pose;
    seen += full.seen;
    partial +=
        full.seen && (region->x == 0 || region->y == 0 || region->br().x == 208 || region->br().y == 160);
  }
  EXPECT_GT(seen, kPoses / 10) << "the test means something only if balls are often seen";
  EXPECT_GT(partial, 10) << "and often cut by the image's edge";
}

TEST(BallRegion, IsSmallForAFarBallAndNothingForAHiddenOne) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.radius = 0.04;
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 1.0, 0, 0);
  const auto region = klopfdog::sim::ball_image_region(scene);
  ASSERT_TRUE(region);
  EXPECT_LT(region->area(), 208 * 160 / 20);
  EXPECT_TRUE(region->contains(cv::Point(103, 79)));
  scene.ball.visible = false;
  EXPECT_FALSE(klopfdog::sim::ball_image_region(scene));
}

TEST(FrustumSkip, AHiddenBallIsSkippedAndABallAheadIsNot) {
  CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, 0.5, 0, 0);
  EXPECT_TRUE(klopfdog::sim::ball_may_be_visible(scene));
  scene.ball.visible = false;
  EXPECT_FALSE(klopfdog::sim::ball_may_be_visible(scene));
  scene.ball.visible = true;
  scene.ball.centre = {-0.5, 0.0, 0.5};  // behind the camera
  EXPECT_FALSE(klopfdog::sim::ball_may_be_visible(scene));
}

TEST(ProjectToImage, TheOpticalAxisHitsTheImageCentreAndTheEdgesTheFieldOfView) {
  const CameraScene scene = klopfdog::test::level_camera_scene();
  const auto centre =
      klopfdog::sim::project_to_image(scene, klopfdog::test::in_front_of_level_camera(scene, 1, 0, 0));
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, 103.5, 1e-9);
  EXPECT_NEAR(centre->y, 79.5, 1e-9);
  // A point on the right edge of the horizontal field of view lands on the image's right border.
  const double half = 56.9 / 2;
  const auto right =
      klopfdog::sim::project_to_image(scene, {1.0, -std::tan(klopfdog::test::degrees_to_radians(half)), 0.5});
  EXPECT_NEAR(right->x, 207.5, 1e-9);
  EXPECT_FALSE(klopfdog::sim::project_to_image(scene, {-1.0, 0.0, 0.5}));
}
