// Ball-colour calibration from one captured frame: find the ball with a loose pink
// range, then fit the detector's range to the chroma of its pixels.
#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "klopfdog/robot/vision.hpp"

namespace klopfdog::vision {
namespace {

// Wide enough to catch a pink ball from dim to bright light, narrow enough to leave
// out grey, white, red and skin: red (Cb well under 128) and near-grey chroma are out.
const BallColourRange kSearchRange{138, 255, 112, 215, 30};

using Histogram = std::array<long, 256>;

// The value below which `fraction` of the histogram's samples lie.
int percentile(const Histogram& histogram, long total, double fraction) {
  const long wanted = static_cast<long>(fraction * static_cast<double>(total));
  long seen = 0;
  for (int value = 0; value < 256; ++value) {
    seen += histogram[static_cast<std::size_t>(value)];
    if (seen > wanted) return value;
  }
  return 255;
}

cv::Rect checked_region(const cv::Mat& bgr, std::optional<cv::Rect> hint) {
  const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
  if (!hint) return whole;
  const cv::Rect region = *hint & whole;
  if (region.area() == 0) throw CalibrationError("the region hint lies outside the image");
  return region;
}

}  // namespace

BallColourRange calibrate_ball_colour(const cv::Mat& bgr, std::optional<cv::Rect> hint, int margin) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw CalibrationError("the frame is not a BGR image (8-bit, 3 channels)");
  const cv::Mat region(bgr, checked_region(bgr, hint));
  cv::Mat ycrcb, mask, labels, stats, centroids;
  cv::cvtColor(region, ycrcb, cv::COLOR_BGR2YCrCb);
  cv::inRange(ycrcb, cv::Scalar(0, kSearchRange.cr_min, kSearchRange.cb_min),
              cv::Scalar(255, kSearchRange.cr_max, kSearchRange.cb_max), mask);
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  for (int label = 1; label < count; ++label)
    if (best == 0 || stats.at<int>(label, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA))
      best = label;
  if (best == 0 || stats.at<int>(best, cv::CC_STAT_AREA) < kSearchRange.min_pixels)
    throw CalibrationError("no pink ball in the frame: show the ball to the camera and capture again");

  Histogram cr{}, cb{};
  long total = 0;
  for (int row = 0; row < ycrcb.rows; ++row)
    for (int column = 0; column < ycrcb.cols; ++column) {
      if (labels.at<int>(row, column) != best) continue;
      const cv::Vec3b pixel = ycrcb.at<cv::Vec3b>(row, column);
      ++cr[pixel[1]];
      ++cb[pixel[2]];
      ++total;
    }
  // Percentiles, not extremes: the blob's rim mixes ball and background colours.
  BallColourRange range;
  range.cr_min = std::clamp(percentile(cr, total, 0.02) - margin, 0, 255);
  range.cr_max = std::clamp(percentile(cr, total, 0.98) + margin, 0, 255);
  range.cb_min = std::clamp(percentile(cb, total, 0.02) - margin, 0, 255);
  range.cb_max = std::clamp(percentile(cb, total, 0.98) + margin, 0, 255);
  range.min_pixels = BallColourRange{}.min_pixels;
  return range;
}

}  // namespace klopfdog::vision
