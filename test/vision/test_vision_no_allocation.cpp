// The camera frame path allocates nothing after warm-up; the detector allocates only
// inside cv::connectedComponentsWithStats, and only on a frame that may hold a ball.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "../support/allocation_counter.hpp"
#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

using klopfdog::test::AllocationScope;

namespace {

constexpr int kFrames = 60;

klopfdog::sim::CameraScene scene_for_frame(int frame, bool with_ball) {
  klopfdog::sim::CameraScene scene = klopfdog::test::level_camera_scene();
  scene.ball.centre =
      klopfdog::test::in_front_of_level_camera(scene, 0.4 + 0.01 * frame, frame % 20 - 10.0, -5.0);
  scene.ball.visible = with_ball;
  scene.light_level = 0.8 + 0.005 * frame;
  scene.camera.forward = {1.0, 0.002 * frame, -0.1};
  return scene;
}

}  // namespace

// Everything the renderer owns (context, buffers, display lists, texture, images)
// is made once. What still allocates is inside Mesa's llvmpipe, measured here with
// Mesa 22.3: glFinish allocates 3 blocks a frame (its flush of the rasteriser's
// scene: a fence and bin storage), and each primitive drawn allocates 1..2 more
// (the floor's glEnd, and every glCallList of a ball or box: the draw module's
// per-draw vertex storage). None of it grows: every frame of the same scene costs
// the same, and nothing is left behind.
constexpr long kMesaAllocationsPerFinish = 3;
constexpr long kMesaAllocationsPerPrimitive = 2;

TEST(VisionNoAllocation, RenderingAllocatesOnlyInsideMesaAndNeverMore) {
  klopfdog::sim::CameraRenderer renderer;
  klopfdog::sim::CameraScene scene = scene_for_frame(0, true);
  klopfdog::sim::SceneBox wall;
  wall.centre = {1.5, 0.3, 0.2};
  scene.boxes.assign(3, wall);
  for (int frame = 0; frame < 5; ++frame) renderer.render(scene);
  const long primitives = 1 + 1 + static_cast<long>(scene.boxes.size());  // floor, ball, boxes
  const long bound = kMesaAllocationsPerFinish + kMesaAllocationsPerPrimitive * primitives;
  long worst = 0, total = 0;
  for (int frame = 0; frame < kFrames; ++frame) {
    const auto next = scene_for_frame(frame, frame % 3 != 0);
    scene.camera = next.camera;  // the caller refills the scene in place, as the simulator does
    scene.ball = next.ball;
    scene.light_level = next.light_level;
    AllocationScope scope;
    renderer.render(scene);
    worst = std::max(worst, scope.count());
    total += scope.count();
  }
  EXPECT_LE(worst, bound) << "allocations in one frame, beyond Mesa's own per-flush and per-draw ones";
  std::printf("render: %.1f allocations a frame on average, at most %ld (all inside Mesa)\n",
              static_cast<double>(total) / kFrames, worst);
  // The same frame twice costs the same: nothing accumulates.
  AllocationScope first;
  renderer.render(scene);
  const long once = first.count();
  AllocationScope second;
  renderer.render(scene);
  EXPECT_EQ(second.count(), once);
}

TEST(VisionNoAllocation, DetectingAFrameWithoutBallColourAllocatesNothing) {
  klopfdog::sim::CameraRenderer renderer;
  const cv::Mat frame = renderer.render(scene_for_frame(0, false)).clone();
  klopfdog::vision::BallDetector detector;
  detector.detect(frame);
  AllocationScope scope;
  for (int i = 0; i < kFrames; ++i) ASSERT_FALSE(detector.detect(frame).seen);
  EXPECT_EQ(scope.count(), 0);
}

// With ball colour in the frame, cv::connectedComponentsWithStats runs, and it
// allocates on every call: its union-find table, its per-thread stripes and the
// per-label accumulators of its statistics. OpenCV gives no way to hand it that memory. Everything else in
// detect() reuses the detector's buffers, so detect() allocates exactly what that
// one call allocates on the same mask.
TEST(VisionNoAllocation, DetectingABallAllocatesOnlyInsideConnectedComponents) {
  klopfdog::sim::CameraRenderer renderer;
  const cv::Mat frame = renderer.render(scene_for_frame(10, true)).clone();
  klopfdog::vision::BallDetector detector;
  ASSERT_TRUE(detector.detect(frame).seen);

  AllocationScope whole_detect;
  for (int i = 0; i < kFrames; ++i) detector.detect(frame);
  const long by_detect = whole_detect.count();

  cv::Mat labels(frame.size(), CV_32S), stats, centroids;
  const cv::Mat mask = detector.last_mask().clone();
  cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  AllocationScope labelling_only;
  for (int i = 0; i < kFrames; ++i)
    cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const long by_labelling = labelling_only.count();

  // OpenCV's thread pool, which the labelling runs on, allocates now and then when a
  // worker thread first takes a stripe: a few blocks either way over the whole run.
  EXPECT_NEAR(by_detect, by_labelling, 6) << "detect() allocates beyond cv::connectedComponentsWithStats";
  RecordProperty("allocations_per_detect", static_cast<int>(by_detect / kFrames));
  std::printf("allocations per detect with a ball: %ld (all in cv::connectedComponentsWithStats)\n",
              by_detect / kFrames);
}

TEST(VisionNoAllocation, ConvertingYCrCbPlanesAllocatesNothingAfterWarmUp) {
  klopfdog::sim::CameraRenderer renderer;
  cv::Mat ycrcb, planes[3], bgr, scratch;
  cv::cvtColor(renderer.render(scene_for_frame(0, true)), ycrcb, cv::COLOR_BGR2YCrCb);
  cv::split(ycrcb, planes);
  klopfdog::vision::ycrcb_planes_to_bgr(planes[0], planes[1], planes[2], bgr, scratch);
  AllocationScope scope;
  for (int i = 0; i < kFrames; ++i)
    klopfdog::vision::ycrcb_planes_to_bgr(planes[0], planes[1], planes[2], bgr, scratch);
  EXPECT_EQ(scope.count(), 0);
}
