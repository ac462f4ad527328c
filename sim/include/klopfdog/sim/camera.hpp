// The simulated ERS-7 nose camera: renders a plain description of what is in front
// of the dog offscreen (OSMesa), without knowing about the physics that fills it in.
// Camera model, cost and the skip rule: docs/vision.md.
#pragma once

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "klopfdog/robot/ers7.hpp"
#include "klopfdog/sim/geometry.hpp"

namespace klopfdog::sim {

struct SceneColour {  // linear RGB, each in [0, 1]
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
};

// A pink that, lit as the renderer lights it, falls inside the ERS-7 sample's ball
// range (docs/vision.md), from the ball's shaded underside to its lit top.
inline constexpr SceneColour kBallPink{1.0f, 0.35f, 0.65f};

struct SceneBall {
  Vec3 centre{0.3, 0.0, 0.03};
  double radius = 0.03;
  bool visible = true;  // false: the trainer has hidden it; it is not drawn
  SceneColour colour = kBallPink;
};

// A box: the centre, half its size along its own axes, and its orientation as a
// row-major rotation matrix whose columns are the box's axes in world coordinates.
struct SceneBox {
  Vec3 centre;
  Vec3 half_extents{0.05, 0.05, 0.05};
  Rotation rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};
  SceneColour colour{0.45f, 0.42f, 0.38f};
};

struct SceneFloor {
  SceneColour colour{0.55f, 0.55f, 0.55f};
  SceneColour second_colour{0.45f, 0.45f,
                            0.45f};  // of a checkerboard; the same as `colour` for a plain floor
  double tile_size = 0.2;
};

struct CameraScene {
  CameraPose camera;
  SceneBall ball;
  SceneFloor floor;
  std::vector<SceneBox>
      boxes;  // walls, and the dog's own legs and body if wanted; refill with clear() + push_back,
              // which keeps the vector's capacity, so the frame path does not allocate
  double light_level = 1.0;  // scales the room's light: 1 is the normal room, 0.5 a dim one
};

inline constexpr double kNearClip = 0.01;  // metres: the camera sees nothing closer than 1 cm
inline constexpr double kFarClip = 40.0;

// Renders scenes at one resolution (by default the ERS-7's 208 x 160 layer) with the
// ERS-7's field of view. The OSMesa context and every buffer are made once, in the
// constructor; render() reuses them. Not thread-safe; one renderer per thread.
class CameraRenderer {
 public:
  explicit CameraRenderer(cv::Size size = {ers7::kCameraWidth, ers7::kCameraHeight});
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // The frame as BGR (CV_8UC3), row 0 at the top. The image is owned by the renderer
  // and overwritten by the next render().
  const cv::Mat& render(const CameraScene& scene);
  // Renders only the pixels inside `region` (clipped to the image); the rest of the
  // returned image is left as an earlier render made it. The ball's region
  // (ball_image_region) is all a detector needs, at a quarter of the cost or less.
  const cv::Mat& render_region(const CameraScene& scene, cv::Rect region);
  cv::Size size() const { return size_; }

 private:
  struct Gl;  // the OSMesa context and GL objects, kept out of this header
  std::unique_ptr<Gl> gl_;
  cv::Size size_;
  cv::Mat bgra_;  // what OSMesa renders into
  cv::Mat bgr_;
};

// False only when the ball cannot appear in the image: it is hidden, or it lies (with
// a margin of a few pixels) wholly outside the view frustum. A simulator may then
// skip the render and report "no ball". Occlusion is not considered (conservative).
bool ball_may_be_visible(const CameraScene& scene,
                         cv::Size image = {ers7::kCameraWidth, ers7::kCameraHeight});

// The pixels the ball can cover: the bounding box of the sphere's projection, widened
// by `margin_px` and clipped to the image; the whole image when the ball is too close
// to the camera to bound, nothing when ball_may_be_visible is false. No other
// surface has the ball's colour, so a detector that looks only here, on an image
// rendered only here, gives the same answer as on a full render (test/vision).
std::optional<cv::Rect> ball_image_region(const CameraScene& scene,
                                          cv::Size image = {ers7::kCameraWidth, ers7::kCameraHeight},
                                          int margin_px = 3);

// Where a world point appears in the image, in pixels with (0, 0) the centre of the
// top-left pixel (the detector's pixel_x, pixel_y); nothing if it is behind the camera.
std::optional<cv::Point2d> project_to_image(const CameraScene& scene, Vec3 world_point,
                                            cv::Size image = {ers7::kCameraWidth, ers7::kCameraHeight});

}  // namespace klopfdog::sim
