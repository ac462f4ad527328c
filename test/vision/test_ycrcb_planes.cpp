// The robot streams Y, Cr and Cb planes; converted to BGR they give the detector the
// same answer as the BGR frame, at the full 208x160 layer and at the 104x80 one.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "klopfdog/robot/vision.hpp"
#include "scenes.hpp"

namespace {

void expect_same_answer_from_planes(cv::Size size) {
  klopfdog::sim::CameraRenderer renderer(size);
  klopfdog::vision::BallDetector from_bgr, from_planes;
  cv::Mat ycrcb, bgr_again, scratch;
  cv::Mat planes[3];
  const double scale = size.width / 208.0;
  for (double distance : {0.3, 0.6, 1.2}) {
    for (double right_deg : {-15.0, 0.0, 20.0}) {
      klopfdog::sim::CameraScene scene = klopfdog::test::level_camera_scene();
      scene.ball.centre = klopfdog::test::in_front_of_level_camera(scene, distance, right_deg, -6.0);
      const cv::Mat& bgr = renderer.render(scene);
      cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
      cv::split(ycrcb, planes);  // what the ERS-7 delivers: three separate layers
      klopfdog::vision::ycrcb_planes_to_bgr(planes[0], planes[1], planes[2], bgr_again, scratch);
      const auto expected = from_bgr.detect(bgr);
      const auto ball = from_planes.detect(bgr_again);
      SCOPED_TRACE(testing::Message()
                   << size << ", ball at " << distance << " m, " << right_deg << " deg right");
      ASSERT_TRUE(expected.seen);
      ASSERT_EQ(ball.seen, expected.seen);
      // The round trip through YCrCb rounds each channel, which may move a rim pixel across the threshold.
      EXPECT_NEAR(ball.pixel_x, expected.pixel_x, 0.5 * scale + 0.1);
      EXPECT_NEAR(ball.pixel_y, expected.pixel_y, 0.5 * scale + 0.1);
      EXPECT_NEAR(ball.pixel_count, expected.pixel_count, 0.03 * expected.pixel_count + 2);
      const auto projected = klopfdog::sim::project_to_image(scene, scene.ball.centre, size);
      EXPECT_NEAR(ball.pixel_x, projected->x, 3.0 * scale);
      EXPECT_NEAR(ball.pixel_y, projected->y, 3.0 * scale);
    }
  }
}

}  // namespace

TEST(YCrCbPlanes, GiveTheSameAnswerAsBgrAtTheFullLayer) { expect_same_answer_from_planes({208, 160}); }

TEST(YCrCbPlanes, GiveTheSameAnswerAsBgrAtTheHalfLayer) { expect_same_answer_from_planes({104, 80}); }
