#include "klopfdog/sim/nose_camera_scene.hpp"

namespace klopfdog::sim {
void fill_nose_camera_scene(const DogWorld& world, CameraScene& scene) noexcept {
  const WorldSample& s = world.sensors();
  scene.camera = s.camera;
  scene.ball.centre = s.ball_position;
  scene.ball.radius = kBallRadius;
  scene.ball.visible = s.ball_visible;
  scene.boxes.clear();
  for (std::size_t i = 0; i < world.wall_count() && scene.boxes.size() < scene.boxes.capacity(); ++i) {
    const ShapeBox wall = world.wall(i);
    SceneBox box;
    box.centre = wall.centre;
    box.half_extents = wall.half_extents;
    box.rotation = wall.rotation;
    scene.boxes.push_back(box);
  }
}

}  // namespace klopfdog::sim
