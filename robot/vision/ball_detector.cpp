#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "klopfdog/robot/vision.hpp"

namespace klopfdog::vision {

BallDetector::BallDetector(BallColourRange range, cv::Size expected_size) : range_(range) {
  reserve(expected_size);
}

// cv::Mat::create is a no-op when the size and type already match, so calling this
// every frame costs nothing once the images exist.
void BallDetector::reserve(cv::Size size) {
  ycrcb_.create(size, CV_8UC3);
  mask_.create(size, CV_8UC1);
  labels_.create(size, CV_32SC1);
}

hal::BallSighting BallDetector::detect(const cv::Mat& bgr) {
  return detect(bgr, cv::Rect(0, 0, bgr.cols, bgr.rows));
}

hal::BallSighting BallDetector::detect(const cv::Mat& bgr, cv::Rect search) {
  CV_Assert(bgr.type() == CV_8UC3 && !bgr.empty());
  reserve(bgr.size());
  search &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (search.area() == 0) return {};
  cv::Mat ycrcb = ycrcb_(search);  // a header into ycrcb_: converting into it writes in place
  cv::cvtColor(bgr(search), ycrcb, cv::COLOR_BGR2YCrCb);
  // Most simulated frames hold no ball: counting is cheap and allocates nothing,
  // while labelling allocates, so label only when a ball is possible.
  if (threshold_chroma(search) < range_.min_pixels) return {};
  return largest_blob(bgr.size());
}

// The same test as cv::inRange on the Cr and Cb channels, written out because
// cv::inRange with scalar bounds allocates a scratch buffer on every call.
// Also notes the bounding box of the ball-coloured pixels, so that labelling looks
// only there: the ball usually covers a small part of the frame.
int BallDetector::threshold_chroma(cv::Rect search) {
  int ball_coloured = 0;
  int top = ycrcb_.rows, bottom = -1, left = ycrcb_.cols, right = -1;
  const int first = search.x, end = search.x + search.width;
  for (int row = search.y; row < search.y + search.height; ++row) {
    const unsigned char* pixel = ycrcb_.ptr<unsigned char>(row) + 3 * first;
    unsigned char* out = mask_.ptr<unsigned char>(row);
    int in_row = 0;
    for (int column = first; column < end; ++column, pixel += 3) {
      const bool inside = pixel[1] >= range_.cr_min && pixel[1] <= range_.cr_max &&
                          pixel[2] >= range_.cb_min && pixel[2] <= range_.cb_max;
      out[column] = inside ? 255 : 0;
      in_row += inside;
    }
    if (in_row == 0) continue;
    top = std::min(top, row);
    bottom = row;
    for (int column = first; column < end; ++column)
      if (out[column]) {
        left = std::min(left, column);
        break;
      }
    for (int column = end - 1; column >= first; --column)
      if (out[column]) {
        right = std::max(right, column);
        break;
      }
    ball_coloured += in_row;
  }
  colour_box_ = ball_coloured ? cv::Rect(left, top, right - left + 1, bottom - top + 1) : cv::Rect();
  return ball_coloured;
}

hal::BallSighting BallDetector::largest_blob(cv::Size size) {
  // ROIs of the detector's own images: headers only, no pixels are copied or allocated.
  cv::Mat labels = labels_(colour_box_);
  const int count =
      cv::connectedComponentsWithStats(mask_(colour_box_), labels, stats_, centroids_, 8, CV_32S);
  int best = 0;
  int best_area = 0;
  for (int label = 1; label < count; ++label) {
    const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
    if (area > best_area) {
      best = label;
      best_area = area;
    }
  }
  if (best_area < range_.min_pixels) return {};
  hal::BallSighting ball;
  ball.seen = true;
  ball.pixel_count = best_area;
  ball.pixel_x = colour_box_.x + centroids_.at<double>(best, 0);
  ball.pixel_y = colour_box_.y + centroids_.at<double>(best, 1);
  ball.x = (ball.pixel_x + 0.5) / size.width;
  ball.y = (ball.pixel_y + 0.5) / size.height;
  ball.area = static_cast<double>(best_area) / (static_cast<double>(size.width) * size.height);
  return ball;
}

void ycrcb_planes_to_bgr(const cv::Mat& y, const cv::Mat& cr, const cv::Mat& cb, cv::Mat& bgr,
                         cv::Mat& scratch) {
  CV_Assert(y.type() == CV_8UC1 && cr.type() == CV_8UC1 && cb.type() == CV_8UC1);
  CV_Assert(y.size() == cr.size() && y.size() == cb.size());
  scratch.create(y.size(), CV_8UC3);
  bgr.create(y.size(), CV_8UC3);
  const cv::Mat planes[] = {y, cr, cb};
  cv::merge(planes, 3, scratch);
  cv::cvtColor(scratch, bgr, cv::COLOR_YCrCb2BGR);
}

}  // namespace klopfdog::vision
