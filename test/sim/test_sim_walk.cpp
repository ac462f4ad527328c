// Walking forward and backward on the real ODE dog. The open-loop trot's heading is
// chaotic: a small change anywhere (a solver seed, a rest before the walk) moves one
// walk's sideways drift between about 0 % and 40 % (docs/simulator.md), so the
// heading is judged over five seeds, by the median.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "sim_fixtures.hpp"

namespace klopfdog::sim::testing {
namespace {

struct WalkResult {
  double along = 0.0;     // displacement along the starting heading, metres
  double sideways = 0.0;  // across it
  double least_upright = 1.0;
  double lowest = 1.0;
};

WalkResult walk(motion::Motion direction, double seconds, double step_s = 0.002, std::uint64_t seed = 7) {
  DogWorldConfig config = config_for(motion::kStand, seed);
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

// Each walk of five seeds goes at least `min_along` metres (signed: backward is
// negative) and stays upright; the median sideways share stays under 20 %.
void expect_walks_straight(const char* name, motion::Motion direction, double min_along, double step_s) {
  std::vector<double> sideways_share;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const WalkResult r = walk(direction, 10.0, step_s, seed);
    std::printf("seed %d ", static_cast<int>(seed));
    report(name, r, 10.0);
    EXPECT_GE(r.along / min_along, 1.0) << "seed " << seed;
    EXPECT_GT(r.least_upright, 0.95) << "seed " << seed;
    EXPECT_GT(r.lowest, 0.1) << "seed " << seed;
    sideways_share.push_back(std::fabs(r.sideways / r.along));
  }
  std::sort(sideways_share.begin(), sideways_share.end());
  std::printf("%s: median sideways %.0f %% of the way\n", name, 100 * sideways_share[2]);
  EXPECT_LT(sideways_share[2], 0.2);
}

TEST(SimWalk, ForwardTenSecondsGoesAMetreStraightAndUpright) {
  expect_walks_straight("walk forward", motion::kWalkForward, 1.0, 0.002);
}

TEST(SimWalk, BackwardTenSecondsGoesHalfAMetreBack) {
  expect_walks_straight("walk backward", motion::kWalkBackward, -0.5, 0.002);
}

TEST(SimWalk, ForwardAlsoWalksAtTheOneMillisecondStep) {
  expect_walks_straight("walk forward at 1 ms", motion::kWalkForward, 1.0, 0.001);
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
