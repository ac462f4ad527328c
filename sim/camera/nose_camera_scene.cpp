#include "klopfdog/sim/nose_camera_scene.hpp"

namespace klopfdog::sim {
namespace {

SceneVector scene_vector(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

void fill_nose_camera_scene(const DogWorld& world, CameraScene& scene) noexcept {
  const WorldSample& s = world.sensors();
  scene.camera.position = scene_vector(s.camera.position);
  scene.camera.forward = scene_vector(s.camera.forward);
  scene.camera.up = scene_vector(s.camera.up);
  scene.ball.centre = scene_vector(s.ball_position);
  scene.ball.radius = kBallRadius;
  scene.ball.visible = s.ball_visible;
  scene.boxes.clear();
  for (std::size_t i = 0; i < world.wall_count() && scene.boxes.size() < scene.boxes.capacity(); ++i) {
    const ShapeBox wall = world.wall(i);
    SceneBox box;
    box.centre = scene_vector(wall.centre);
    box.half_extents = scene_vector(wall.half_extents);
    box.rotation = wall.rotation;
    scene.boxes.push_back(box);
  }
}

}  // namespace klopfdog::sim
