// The simulator's geometry, one type per concept for the dog's world and for the camera
// that renders it: world coordinates in metres, z up, the floor the plane z = 0.
#pragma once

#include <array>

namespace klopfdog::sim {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// Row-major 3x3; its columns are a body's (or a box's) x, y, z axes in world coordinates.
using Rotation = std::array<double, 9>;

// Where a camera is and which way it looks.
struct CameraPose {
  Vec3 position;
  Vec3 forward{1.0, 0.0, 0.0};  // unit vector along the optical axis
  Vec3 up{0.0, 0.0, 1.0};       // unit vector, the image's up; need not be exactly orthogonal to forward
};

}  // namespace klopfdog::sim
