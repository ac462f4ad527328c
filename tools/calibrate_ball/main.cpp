// klopfdog calibrate-ball IMAGE.png [--out CALIB.yaml] [--region X,Y,W,H]
// Fits the ball-colour range to a captured camera frame and writes the `ball:`
// section of a calibration file.
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "cli.hpp"
#include "klopfdog/robot/vision.hpp"

namespace {
const char* kUsage =
    "usage: klopfdog calibrate-ball IMAGE.png [--out CALIB.yaml] [--region X,Y,W,H]\n"
    "  Finds the pink ball in IMAGE.png (within the region, if given), derives its colour range and\n"
    "  writes ball: {cr: [lo, hi], cb: [lo, hi], min_pixels: N} into CALIB.yaml (default calibration.yaml),\n"
    "  keeping the file's other sections. Exit 2 when the image cannot be read or shows no ball.\n";

std::optional<cv::Rect> parse_region(const std::string& text) {
  if (text.empty()) return std::nullopt;
  cv::Rect region;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d%c", &region.x, &region.y, &region.width, &region.height,
                  &tail) != 4 ||
      region.width <= 0 || region.height <= 0)
    throw klopfdog::cli::UsageError("--region must be X,Y,W,H with a positive width and height");
  return region;
}
}  // namespace

// Reading the image, fitting the range and merging it into the file all depend on
// the inputs, so all of it is checked before the job, which reports the result.
int main(int argc, char** argv) {
  using namespace klopfdog;
  return cli::run_command(
      "klopfdog calibrate-ball", kUsage, argc, argv, [](cli::Arguments& args) -> cli::Job {
        const std::string out_path = args.option("out", "calibration.yaml");
        const auto region = parse_region(args.option("region", ""));
        const auto files = args.positional();
        if (files.size() != 1) throw cli::UsageError("give one IMAGE.png");
        const std::string& image_path = files[0];
        const cv::Mat frame = cv::imread(image_path, cv::IMREAD_COLOR);
        if (frame.empty()) throw std::runtime_error(image_path + ": cannot read the image");
        vision::BallColourRange range;
        try {
          range = vision::calibrate_ball_colour(frame, region);
          vision::save_ball_calibration(out_path, range);
        } catch (const vision::CalibrationError& error) {
          throw std::runtime_error(image_path + ": " + error.what());
        }
        return [range, out_path] {
          std::printf("ball: cr %d..%d, cb %d..%d, min_pixels %d -> %s\n", range.cr_min, range.cr_max,
                      range.cb_min, range.cb_max, range.min_pixels, out_path.c_str());
          return cli::kExitOk;
        };
      });
}
