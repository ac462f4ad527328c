// The camera's frame and lens, shared by the renderer, the projection and the skip test.
#pragma once

#include <cmath>
#include <numbers>

#include "klopfdog/sim/camera.hpp"

namespace klopfdog::sim::detail {

inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 v) { return {s * v.x, s * v.y, s * v.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Vec3 normalised(Vec3 v) { return (1.0 / std::sqrt(dot(v, v))) * v; }

// Right-handed camera frame: x right, y up, the optical axis along `forward`.
struct CameraBasis {
  Vec3 right;
  Vec3 up;
  Vec3 forward;
};

inline CameraBasis camera_basis(const CameraPose& pose) {
  const Vec3 forward = normalised(pose.forward);
  const Vec3 right = normalised(cross(forward, pose.up));
  return {right, cross(right, forward), forward};
}

// A point in camera coordinates: x right, y up, z depth along the optical axis.
inline Vec3 to_camera(const CameraPose& pose, const CameraBasis& basis, Vec3 world) {
  const Vec3 offset = world - pose.position;
  return {dot(offset, basis.right), dot(offset, basis.up), dot(offset, basis.forward)};
}

inline double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
inline double half_width_tangent() { return std::tan(radians(ers7::kCameraHorizontalFovDeg) / 2.0); }
inline double half_height_tangent() { return std::tan(radians(ers7::kCameraVerticalFovDeg) / 2.0); }

}  // namespace klopfdog::sim::detail
