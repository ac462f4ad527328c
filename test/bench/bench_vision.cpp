// Per-frame cost of the simulated camera: render only, detect only, and both, at
// the ERS-7's 208x160 layer and (detect) at the 104x80 layer.
#include <benchmark/benchmark.h>

#include "klopfdog/robot/vision.hpp"
#include "klopfdog/sim/camera.hpp"

namespace {

klopfdog::sim::CameraScene ball_ahead(bool visible) {
  klopfdog::sim::CameraScene scene;
  scene.camera.position = {0.0, 0.0, 0.2};
  scene.camera.forward = {1.0, 0.0, -0.25};
  scene.ball.centre = {0.5, 0.05, 0.03};
  scene.ball.visible = visible;
  return scene;
}

void BM_Render(benchmark::State& state) {
  klopfdog::sim::CameraRenderer renderer;
  const auto scene = ball_ahead(true);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene).data);
}

void BM_Detect(benchmark::State& state) {
  const cv::Size size(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  klopfdog::sim::CameraRenderer renderer(size);
  const cv::Mat frame = renderer.render(ball_ahead(state.range(2) != 0)).clone();
  klopfdog::vision::BallDetector detector({}, size);
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(frame));
}

void BM_RenderAndDetect(benchmark::State& state) {
  klopfdog::sim::CameraRenderer renderer;
  klopfdog::vision::BallDetector detector;
  const auto scene = ball_ahead(true);
  for (auto _ : state) benchmark::DoNotOptimize(detector.detect(renderer.render(scene)));
}

void BM_SkipTest(benchmark::State& state) {
  const auto scene = ball_ahead(true);
  for (auto _ : state) benchmark::DoNotOptimize(klopfdog::sim::ball_may_be_visible(scene));
}

}  // namespace

BENCHMARK(BM_Render)->Unit(benchmark::kMicrosecond);
// Arguments: width, height, ball in the frame (1) or not (0).
BENCHMARK(BM_Detect)
    ->Args({208, 160, 1})
    ->Args({208, 160, 0})
    ->Args({104, 80, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RenderAndDetect)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkipTest);
BENCHMARK_MAIN();
