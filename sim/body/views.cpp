#include "klopfdog/sim/views.hpp"

#include <cmath>

namespace klopfdog::sim {
namespace {

SceneBox scene_box(const ShapeBox& box, SceneColour colour) {
  SceneBox shape;
  shape.centre = {box.centre.x, box.centre.y, box.centre.z};
  shape.half_extents = {box.half_extents.x, box.half_extents.y, box.half_extents.z};
  shape.rotation = box.rotation;
  shape.colour = colour;
  return shape;
}

}  // namespace

CameraScene third_person_scene(SimBody& body) {
  DogWorld& world = body.world();
  const GroundTruth truth = body.ground_truth();
  CameraScene scene;
  const Vec3& p = truth.torso.position;
  const double hx = truth.torso.rotation[0],
               hy = truth.torso.rotation[3];  // the torso's heading in the world
  constexpr double kBehind = 0.8, kLeft = 0.45, kHeight = 0.5;
  scene.camera.position = {p.x - kBehind * hx - kLeft * hy, p.y - kBehind * hy + kLeft * hx, kHeight};
  const double dx = p.x - scene.camera.position.x, dy = p.y - scene.camera.position.y, dz = p.z - kHeight;
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  scene.camera.forward = {dx / n, dy / n, dz / n};
  scene.ball.centre = {truth.ball_position.x, truth.ball_position.y, truth.ball_position.z};
  scene.ball.radius = kBallRadius;
  scene.ball.visible = truth.ball_visible;
  const SceneColour dog{0.85f, 0.85f, 0.8f};
  scene.boxes.push_back(scene_box(world.torso_box(), dog));
  scene.boxes.push_back(scene_box(world.head_box(), dog));
  for (std::size_t i = 0; i < world.wall_count(); ++i)
    scene.boxes.push_back(scene_box(world.wall(i), SceneBox{}.colour));
  return scene;
}

}  // namespace klopfdog::sim
