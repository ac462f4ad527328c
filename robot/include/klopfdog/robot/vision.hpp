// Pink-ball detection for the ERS-7's nose camera, shared by the simulated and the
// real dog: it takes an image, never the simulator. Method and figures: docs/vision.md.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "klopfdog/robot/calibration.hpp"
#include "klopfdog/robot/hal.hpp"

namespace klopfdog::vision {

// The range the detector looks for is the robot's calibrated one (calibration.hpp).
using BallColourRange = hal::BallColourRange;

// Normalised coordinates: x right and y down, both in [0, 1], with (0, 0) the top-left
// corner of the image and (1, 1) the bottom-right one; a pixel centre (u, v) maps to
// ((u + 0.5) / width, (v + 0.5) / height).

// Finds the largest blob of ball colour in a BGR image (CV_8UC3, any resolution).
// Working images are kept between frames: after the first frame of a given size the
// only allocation left is inside cv::connectedComponentsWithStats (its union-find
// table), and it is skipped when too few pixels have the ball's colour to make a ball.
class BallDetector {
 public:
  explicit BallDetector(BallColourRange range = {}, cv::Size expected_size = {208, 160});

  hal::BallSighting detect(const cv::Mat& bgr);
  // Looks only inside `search` (clipped to the image): pixels outside it are never
  // the ball. Coordinates and area still refer to the whole image.
  hal::BallSighting detect(const cv::Mat& bgr, cv::Rect search);

  void set_range(const BallColourRange& range) { range_ = range; }
  const BallColourRange& range() const { return range_; }
  // The ball-colour mask of the last frame (255 = ball colour), for pictures and tests;
  // outside the last search region it still holds older frames.
  const cv::Mat& last_mask() const { return mask_; }

 private:
  void reserve(cv::Size size);
  int threshold_chroma(
      cv::Rect search);  // fills mask_ from ycrcb_, returns the number of ball-coloured pixels
  hal::BallSighting largest_blob(cv::Size size);

  BallColourRange range_;
  cv::Mat ycrcb_;
  cv::Mat mask_;
  cv::Mat labels_;
  cv::Mat stats_;
  cv::Mat centroids_;
  cv::Rect colour_box_;  // bounds of the last frame's ball-coloured pixels
};

// The ERS-7 delivers a frame as three separate planes, Y, Cr and Cb (CV_8UC1, one
// size). Writes the BGR image to `bgr`, reusing its buffer when it has that size.
// `scratch` holds the merged YCrCb image between calls, so that nothing allocates.
void ycrcb_planes_to_bgr(const cv::Mat& y, const cv::Mat& cr, const cv::Mat& cb, cv::Mat& bgr,
                         cv::Mat& scratch);

// Calibration: a frame with no ball in it, or a hint outside the image.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Derives a colour range from a captured BGR frame showing the ball. The ball is the
// largest blob of a loose pink range (within `hint`, the region it is in, when given);
// the range spans the 2nd..98th percentiles of its pixels' Cr and Cb, widened by
// `margin` on each side. Throws CalibrationError when no ball is found.
BallColourRange calibrate_ball_colour(const cv::Mat& bgr, std::optional<cv::Rect> hint = std::nullopt,
                                      int margin = 12);

// The `ball:` section of a calibration file: ball: {cr: [lo, hi], cb: [lo, hi], min_pixels: N}.
// Saving keeps every other section of an existing file. Both throw CalibrationError
// on a file that cannot be read or written, or a malformed section.
void save_ball_calibration(const std::string& path, const BallColourRange& range);
BallColourRange load_ball_calibration(const std::string& path);

}  // namespace klopfdog::vision
