#include "klopfdog/sim/views.hpp"

#include <cmath>

namespace klopfdog::sim {
namespace {

SceneBox scene_box(const ShapeBox& box, SceneColour colour) {
  SceneBox shape;
  shape.centre = box.centre;
  shape.half_extents = box.half_extents;
  shape.rotation = box.rotation;
  shape.colour = colour;
  return shape;
}

Vec3 apply(const Rotation& r, Vec3 v) {
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
          r[6] * v.x + r[7] * v.y + r[8] * v.z};
}

Rotation times(const Rotation& a, const Rotation& b) {
  Rotation out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) out[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  return out;
}

// A small box at `local` (in the parent box's frame) with the parent's rotation.
SceneBox on(const ShapeBox& parent, Vec3 local, Vec3 half, SceneColour colour) {
  const Vec3 offset = apply(parent.rotation, local);
  return scene_box({{parent.centre.x + offset.x, parent.centre.y + offset.y, parent.centre.z + offset.z},
                    half,
                    parent.rotation},
                   colour);
}

SceneColour scaled(SceneColour c, int intensity) {
  const float k = 0.35f + 0.65f * static_cast<float>(intensity) / 255.0f;
  return {c.r * k, c.g * k, c.b * k};
}

// Face lights' colours, Model Information for ERS-7 3.1.1: mode A white (13 and 14 red),
// mode B green for 1..5, white for 6..12, blue for 13 and 14. The head and back lights'
// colours are not given there; these are ours.
SceneColour face_colour(int light, int mode) {
  const SceneColour white{1.0f, 1.0f, 0.95f}, green{0.2f, 1.0f, 0.3f}, red{1.0f, 0.15f, 0.1f},
      blue{0.2f, 0.4f, 1.0f};
  if (light >= 12) return mode == 0 ? red : blue;
  if (mode == 1 && light < 5) return green;
  return white;
}

}  // namespace

CameraScene third_person_scene(DogWorld& world, const DogLights& lights) {
  const WorldSample& s = world.sensors();
  CameraScene scene;
  const Vec3& p = s.torso.position;
  const double hx = s.torso.rotation[0], hy = s.torso.rotation[3];  // the torso's heading in the world
  constexpr double kBehind = 0.8, kLeft = 0.45, kHeight = 0.5;
  scene.camera.position = {p.x - kBehind * hx - kLeft * hy, p.y - kBehind * hy + kLeft * hx, kHeight};
  const double dx = p.x - scene.camera.position.x, dy = p.y - scene.camera.position.y, dz = p.z - kHeight;
  const double n = std::sqrt(dx * dx + dy * dy + dz * dz);
  scene.camera.forward = {dx / n, dy / n, dz / n};
  scene.ball.centre = s.ball_position;
  scene.ball.radius = kBallRadius;
  scene.ball.visible = s.ball_visible;
  const SceneColour dog{0.85f, 0.85f, 0.8f};
  scene.boxes.push_back(scene_box(world.torso_box(), dog));
  scene.boxes.push_back(scene_box(world.head_box(), dog));
  for (std::size_t i = 0; i < world.wall_count(); ++i)
    scene.boxes.push_back(scene_box(world.wall(i), SceneBox{}.colour));
  add_dog_lights(scene, world, lights);
  return scene;
}

CameraScene third_person_scene(SimBody& body) { return third_person_scene(body.world(), DogLights{}); }

void add_dog_lights(CameraScene& scene, DogWorld& world, const DogLights& lights) {
  const ShapeBox head = world.head_box();
  const ShapeBox torso = world.torso_box();
  const Vec3 hh = head.half_extents, th = torso.half_extents;
  const Vec3 dot{0.004, 0.006, 0.004};
  // Head LEDs on the top of the head, front to back.
  const SceneColour head_colours[6] = {{1.0f, 0.55f, 0.1f}, {1.0f, 1.0f, 0.95f}, {1.0f, 0.15f, 0.1f},
                                       {0.2f, 1.0f, 0.3f},  {0.2f, 0.4f, 1.0f},  {0.3f, 0.6f, 1.0f}};
  for (int i = 0; i < 6; ++i) {
    const int v = lights.intensity[static_cast<std::size_t>(i)];
    if (v <= 0) continue;
    scene.boxes.push_back(
        on(head, {hh.x * (0.6 - 0.25 * i), 0.0, hh.z + dot.z}, dot, scaled(head_colours[i], v)));
  }
  // Face lights on the front of the head: a grid of 4 columns, 13 and 14 below it.
  for (int f = 0; f < 14; ++f) {
    const auto at = static_cast<std::size_t>(6 + f);
    const int v = lights.intensity[at];
    if (v <= 0) continue;
    const double column = f < 12 ? (f % 4) - 1.5 : (f == 12 ? -0.5 : 0.5);
    const double row = f < 12 ? 1.0 - (f / 4) : -2.0;
    scene.boxes.push_back(on(head, {hh.x + dot.x, column * 0.015, row * 0.01}, {0.003, 0.005, 0.004},
                             scaled(face_colour(f, lights.mode[at]), v)));
  }
  // Back lights on the top of the torso: front, middle, rear; colour then white.
  const SceneColour back_colours[3] = {{0.2f, 0.4f, 1.0f}, {1.0f, 0.55f, 0.1f}, {1.0f, 0.15f, 0.1f}};
  for (int b = 0; b < 6; ++b) {
    const int v = lights.intensity[static_cast<std::size_t>(20 + b)];
    if (v <= 0) continue;
    const SceneColour colour = b % 2 == 0 ? back_colours[b / 2] : SceneColour{1.0f, 1.0f, 0.95f};
    scene.boxes.push_back(on(torso,
                             {th.x * (0.3 - 0.3 * (b / 2)), (b % 2 == 0 ? -0.012 : 0.012), th.z + 0.003},
                             {0.012, 0.01, 0.003}, scaled(colour, v)));
  }
  // The ears: thin flaps on the head's sides, hanging down; raised by their angle about
  // the head's forward axis.
  for (int e = 0; e < 2; ++e) {
    const double side = e == 0 ? 1.0 : -1.0;  // left is +y
    const double a = side * lights.ear_rad[static_cast<std::size_t>(e)];
    const Rotation tilt{1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
    ShapeBox hinge = head;
    hinge.rotation = times(head.rotation, tilt);
    const Vec3 pivot = apply(head.rotation, {-hh.x * 0.3, side * hh.y, hh.z * 0.6});
    hinge.centre = {head.centre.x + pivot.x, head.centre.y + pivot.y, head.centre.z + pivot.z};
    scene.boxes.push_back(
        on(hinge, {0.0, side * 0.004, -0.02}, {0.012, 0.003, 0.022}, {0.25f, 0.25f, 0.25f}));
  }
}

}  // namespace klopfdog::sim
