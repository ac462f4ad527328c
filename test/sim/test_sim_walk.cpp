// Walking forward and backward on the real ODE dog.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

struct WalkResult {
  double along = 0.0;     // displacement along the starting heading, metres
  double sideways = 0.0;  // across it
  double least_upright = 1.0;
  double lowest = 1.0;
};

WalkResult walk(motion::Motion direction, double seconds, double step_s = 0.002) {
  DogWorldConfig config = config_for(motion::kStand);
  config.physics_step_s = step_s;
  DrivenDog dog(motion::kStand, config);
  dog.run(0.5);
  const Vec3 start = dog.world.sensors().torso.position;
  const auto& r = dog.world.sensors().torso.rotation;
  const double hx = r[0] / std::hypot(r[0], r[3]);
  const double hy = r[3] / std::hypot(r[0], r[3]);
  dog.generator.request(direction);
  WalkResult result;
  dog.run(seconds, [&](const WorldSample& f) {
    result.least_upright = std::min(result.least_upright, uprightness(f));
    result.lowest = std::min(result.lowest, f.torso.position.z);
  });
  const Vec3 end = dog.world.sensors().torso.position;
  result.along = (end.x - start.x) * hx + (end.y - start.y) * hy;
  result.sideways = -(end.x - start.x) * hy + (end.y - start.y) * hx;
  return result;
}

void report(const char* name, const WalkResult& r, double seconds) {
  std::printf("%s: %.3f m along (%.3f m/s), %.3f m sideways, least upright %.3f, lowest %.3f m\n", name,
              r.along, r.along / seconds, r.sideways, r.least_upright, r.lowest);
}

TEST(SimWalk, ForwardTenSecondsGoesAMetreStraightAndUpright) {
  const WalkResult r = walk(motion::kWalkForward, 10.0);
  report("walk forward", r, 10.0);
  EXPECT_GE(r.along, 1.0);
  EXPECT_LT(std::fabs(r.sideways), 0.2 * r.along);
  EXPECT_GT(r.least_upright, 0.95);
  EXPECT_GT(r.lowest, 0.1);
}

TEST(SimWalk, BackwardTenSecondsGoesHalfAMetreBack) {
  const WalkResult r = walk(motion::kWalkBackward, 10.0);
  report("walk backward", r, 10.0);
  EXPECT_LE(r.along, -0.5);
  EXPECT_LT(std::fabs(r.sideways), 0.2 * std::fabs(r.along));
  EXPECT_GT(r.least_upright, 0.95);
}

TEST(SimWalk, ForwardAlsoWalksAtTheOneMillisecondStep) {
  const WalkResult r = walk(motion::kWalkForward, 10.0, 0.001);
  report("walk forward at 1 ms", r, 10.0);
  EXPECT_GE(r.along, 1.0);
  EXPECT_LT(std::fabs(r.sideways), 0.2 * r.along);
}

TEST(SimWalk, SittingDogStandsUpThenWalks) {
  DrivenDog dog(motion::kSit);
  dog.run(0.5);
  const double x0 = dog.world.sensors().torso.position.x;
  dog.generator.request(motion::kWalkForward);
  double least_upright = 1.0;
  dog.run(5.0, [&](const WorldSample& f) { least_upright = std::min(least_upright, uprightness(f)); });
  EXPECT_GT(dog.world.sensors().torso.position.x - x0, 0.3);
  EXPECT_GT(least_upright, 0.9);
}

}  // namespace
}  // namespace klopfdog::sim::testing
