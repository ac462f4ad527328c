// Pictures of the simulated dog for people: a camera behind it and to its left,
// looking down at it. Shared by `klopfdog sim` and `klopfdog teach`.
#pragma once

#include <array>

#include "klopfdog/sim/camera.hpp"
#include "klopfdog/sim/sim_body.hpp"

namespace klopfdog::sim {

// The ERS-7's lights and ears as an OPEN-R program sets them (kinematic: nothing in the
// physics), in Model Information for ERS-7 appendix A.1's order: 6 head LEDs (head
// colour, head white, mode red, green, blue, wireless), face lights 1..14, back lights
// front colour, front white, middle colour, middle white, rear colour, rear white.
struct DogLights {
  static constexpr int kLeds = 26;
  std::array<int, kLeds> intensity{};  // 0..255; 0 is off
  std::array<int, kLeds> mode{};       // face lights: 0 mode A, 1 mode B
  std::array<double, 2> ear_rad{};     // left, right: 0 down
};

// The scene as that camera sees it: the floor, the ball, the dog's torso and head,
// every wall, and each lit LED and the ears.
CameraScene third_person_scene(SimBody& body);
CameraScene third_person_scene(DogWorld& world, const DogLights& lights);
// Adds the lit LEDs (small boxes in their colour on the face, head and back) and the
// ears (thin boxes on the head, raised by their angle) to a scene.
void add_dog_lights(CameraScene& scene, DogWorld& world, const DogLights& lights);

}  // namespace klopfdog::sim
