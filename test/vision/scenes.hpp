// Scenes for the vision tests: a camera half a metre above the floor, and a ball
// placed by its direction and distance from the camera.
#pragma once

#include <cmath>
#include <numbers>

#include "klopfdog/sim/camera.hpp"

namespace klopfdog::test {

inline double degrees_to_radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// The camera at (0, 0, 0.5) looking along +x, level.
inline sim::CameraScene level_camera_scene() {
  sim::CameraScene scene;
  scene.camera.position = {0.0, 0.0, 0.5};
  scene.camera.forward = {1.0, 0.0, 0.0};
  scene.camera.up = {0.0, 0.0, 1.0};
  return scene;
}

// A point `distance` from the level camera, `right_deg` to the right of and `up_deg`
// above the optical axis.
inline sim::Vec3 in_front_of_level_camera(const sim::CameraScene& scene, double distance, double right_deg,
                                          double up_deg) {
  const double right = std::tan(degrees_to_radians(right_deg));
  const double up = std::tan(degrees_to_radians(up_deg));
  const double norm = std::sqrt(1.0 + right * right + up * up);
  const sim::Vec3& eye = scene.camera.position;
  // +x forward, -y right (z up, right-handed), +z up
  return {eye.x + distance / norm, eye.y - distance * right / norm, eye.z + distance * up / norm};
}

}  // namespace klopfdog::test
