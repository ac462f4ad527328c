// What the simulated dog's nose camera looks at: the physics world described as the
// camera renders it. Shared by the HAL's simulated body and the OPEN-R port's camera.
#pragma once

#include "klopfdog/sim/camera.hpp"
#include "klopfdog/sim/dog_world.hpp"

namespace klopfdog::sim {

// The camera's pose, the ball and every wall of `world`, into `scene`. Refilled in
// place within the boxes' capacity, so the frame path allocates nothing.
void fill_nose_camera_scene(const DogWorld& world, CameraScene& scene) noexcept;

}  // namespace klopfdog::sim
