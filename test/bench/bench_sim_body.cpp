// Real-time factor of the simulated ERS-7 behind the HAL (simulated seconds per
// wall second, one thread): physics alone, and with the 30 Hz camera and ball
// detection, the ball in view the whole time (no render skipped) or out of view.
#include <benchmark/benchmark.h>

#include <stdexcept>

#include "klopfdog/sim/sim_body.hpp"

using namespace klopfdog;

namespace {

enum class Camera { kOff, kBallInView, kBallHidden };

void walk(benchmark::State& state, Camera camera) {
  sim::SimBodyConfig config;
  config.camera = camera != Camera::kOff;
  sim::SimBody body(config);
  // A body that does not start ends the run with the reason, and its smoke test fails.
  hal::Result result = body.configure();
  if (result.ok()) result = body.start();
  if (!result.ok()) throw std::runtime_error(result.reason);
  if (camera == Camera::kBallInView) body.trainer().show_ball_in_front(0.4, 0.0, 0.2);
  hal::SensorUpdate frame;
  for (int i = 0; i < 100; ++i) body.read_update(frame);  // warm-up
  const double start_s = body.ground_truth().time_s;
  for (auto _ : state) {
    body.command(actions::kForward);
    body.read_update(frame);
    if (camera == Camera::kBallInView)
      body.trainer().show_ball_in_front(0.4, 0.0, 0.2);  // the trainer walks along
  }
  const double simulated = body.ground_truth().time_s - start_s;
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["renders"] = body.ground_truth().renders;
}

void BM_SimBodyPhysicsOnly(benchmark::State& state) { walk(state, Camera::kOff); }
void BM_SimBodyCameraBallInView(benchmark::State& state) { walk(state, Camera::kBallInView); }
void BM_SimBodyCameraBallHidden(benchmark::State& state) { walk(state, Camera::kBallHidden); }

}  // namespace

BENCHMARK(BM_SimBodyPhysicsOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimBodyCameraBallInView)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimBodyCameraBallHidden)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
