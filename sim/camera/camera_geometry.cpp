#include <algorithm>
#include <cmath>

#include "camera_geometry.hpp"

namespace klopfdog::sim {
using namespace detail;

std::optional<cv::Point2d> project_to_image(const CameraScene& scene, Vec3 world_point, cv::Size image) {
  const Vec3 point = to_camera(scene.camera, camera_basis(scene.camera), world_point);
  if (point.z <= 0.0) return std::nullopt;
  const double ndc_x = point.x / point.z / half_width_tangent();
  const double ndc_y = point.y / point.z / half_height_tangent();
  // GL puts pixel i's centre at i + 0.5 in window coordinates; the image's row 0 is the top.
  return cv::Point2d((ndc_x + 1.0) / 2.0 * image.width - 0.5, (1.0 - ndc_y) / 2.0 * image.height - 0.5);
}

namespace {

// How far the sphere's centre lies outside the side plane through the eye whose
// inward normal makes half-angle `tangent` with the optical axis, along `lateral`.
double outside_side_plane(double lateral, double depth, double tangent) {
  const double norm = std::sqrt(1.0 + tangent * tangent);
  return (lateral - tangent * depth) / norm;
}

}  // namespace

bool ball_may_be_visible(const CameraScene& scene, cv::Size image) {
  const SceneBall& ball = scene.ball;
  if (!ball.visible || ball.radius <= 0.0) return false;
  const Vec3 centre = to_camera(scene.camera, camera_basis(scene.camera), ball.centre);
  // The margin covers rasterisation (a few pixels at the ball's depth) and rounding:
  // a sphere this much outside every plane leaves no pixel of the image.
  const double pixel_angle =
      std::max(half_width_tangent() * 2.0 / image.width, half_height_tangent() * 2.0 / image.height);
  const double margin = 0.01 * ball.radius + 3.0 * pixel_angle * std::max(centre.z, 0.0) + 1e-4;
  const double reach = ball.radius + margin;
  if (centre.z < kNearClip - reach || centre.z > kFarClip + reach) return false;
  const double tx = half_width_tangent();
  const double ty = half_height_tangent();
  return outside_side_plane(centre.x, centre.z, tx) < reach &&
         outside_side_plane(-centre.x, centre.z, tx) < reach &&
         outside_side_plane(centre.y, centre.z, ty) < reach &&
         outside_side_plane(-centre.y, centre.z, ty) < reach;
}

namespace {

// The extent, along one image axis, of a sphere's projection: the tangent planes
// through the eye that contain the other image axis. `lateral` and `depth` are the
// centre's camera coordinates; returns false when the eye is too close to bound it.
bool projected_extent(double lateral, double depth, double radius, double* low, double* high) {
  const double denominator = depth * depth - radius * radius;
  const double reach = lateral * lateral + denominator;
  if (denominator <= 1e-9 || reach <= 0.0) return false;
  const double root = radius * std::sqrt(reach);
  *low = (lateral * depth - root) / denominator;
  *high = (lateral * depth + root) / denominator;
  return true;
}

}  // namespace

std::optional<cv::Rect> ball_image_region(const CameraScene& scene, cv::Size image, int margin_px) {
  if (!ball_may_be_visible(scene, image)) return std::nullopt;
  const cv::Rect whole(0, 0, image.width, image.height);
  const SceneBall& ball = scene.ball;
  const Vec3 centre = to_camera(scene.camera, camera_basis(scene.camera), ball.centre);
  double x_low, x_high, y_low, y_high;
  if (centre.z < 2.0 * ball.radius || !projected_extent(centre.x, centre.z, ball.radius, &x_low, &x_high) ||
      !projected_extent(centre.y, centre.z, ball.radius, &y_low, &y_high)) {
    return whole;
  }
  // Tangents to pixels: column u has its centre at (ndc_x + 1) / 2 * width - 0.5, and rows grow downwards.
  const double left = (x_low / half_width_tangent() + 1.0) / 2.0 * image.width - margin_px;
  const double right = (x_high / half_width_tangent() + 1.0) / 2.0 * image.width + margin_px;
  const double top = (1.0 - y_high / half_height_tangent()) / 2.0 * image.height - margin_px;
  const double bottom = (1.0 - y_low / half_height_tangent()) / 2.0 * image.height + margin_px;
  const int x0 = static_cast<int>(std::floor(std::max(left, 0.0)));
  const int y0 = static_cast<int>(std::floor(std::max(top, 0.0)));
  const int x1 = static_cast<int>(std::ceil(std::min(right, static_cast<double>(image.width))));
  const int y1 = static_cast<int>(std::ceil(std::min(bottom, static_cast<double>(image.height))));
  if (x1 <= x0 || y1 <= y0) return std::nullopt;
  return cv::Rect(x0, y0, x1 - x0, y1 - y0) & whole;
}

}  // namespace klopfdog::sim
