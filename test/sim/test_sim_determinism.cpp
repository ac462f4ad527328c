// The same seed gives a bit-identical trajectory.
#include <gtest/gtest.h>

#include <vector>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

std::vector<double> trajectory(std::uint64_t seed) {
  DrivenDog dog(motion::kStand, config_for(motion::kStand, seed));
  dog.world.trainer().press(hal::TouchSensor::kBackMiddle);
  std::vector<double> samples;
  for (motion::Motion m : {motion::kWalkForward, motion::kSit, motion::kWalkBackward}) {
    dog.generator.request(m);
    dog.run(2.0, [&](const WorldSample& f) {
      samples.insert(samples.end(),
                     {f.torso.position.x, f.torso.position.y, f.torso.position.z, f.torso.quaternion[0],
                      f.torso.quaternion[3], f.reading.joint_angles_rad[2], f.reading.accelerometer_mps2[2],
                      f.reading.chest_distance_m, static_cast<double>(f.reading.back_middle_touch)});
    });
  }
  return samples;
}

TEST(SimDeterminism, SameSeedGivesABitIdenticalTrajectory) {
  const std::vector<double> first = trajectory(42);
  const std::vector<double> second = trajectory(42);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], second[i]) << "sample " << i;
}

TEST(SimDeterminism, TwoWorldsSteppedInterleavedStayIdentical) {
  DrivenDog a(motion::kWalkForward, config_for(motion::kStand, 5));
  DrivenDog b(motion::kWalkForward, config_for(motion::kStand, 5));
  for (int frame = 0; frame < 250; ++frame) {
    a.frame();
    b.frame();
  }
  EXPECT_EQ(a.world.sensors().torso.position.x, b.world.sensors().torso.position.x);
  EXPECT_EQ(a.world.sensors().torso.quaternion[3], b.world.sensors().torso.quaternion[3]);
}

}  // namespace
}  // namespace klopfdog::sim::testing
