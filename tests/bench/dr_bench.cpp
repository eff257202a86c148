// Dead reckoning: cost per IMU sample (items/s = samples/s) of the lab-floor profile and of the
// detector path, on a synthetic push/stop sequence at 200 Hz.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/dr/dead_reckoning.hpp"
#include "core/dr/profile.hpp"

namespace {

void runDr(benchmark::State& state, const sins::dr::DeadReckoningParams& params) {
  sins::dr::DeadReckoning dr(params);
  const Eigen::Matrix3d C = sins::dcmFromEuler({0.01, -0.02, 0.3});
  const Eigen::Vector3d gravity_body = C.transpose() * Eigen::Vector3d(0, 0, 9.80665);
  const Eigen::Vector3d gyro(0.001, -0.002, 0.01);
  double t = 0.0;
  for (auto _ : state) {
    // 2 s cycle: 1 s push (sin bump), 1 s rest, so both the moving and the ZUPT paths run.
    const double phase = std::fmod(t, 2.0);
    const double a = phase < 1.0 ? 0.5 * std::sin(sins::kPi * phase) : 0.0;
    const Eigen::Vector3d acc_body = gravity_body + C.transpose() * Eigen::Vector3d(a, 0, 0);
    benchmark::DoNotOptimize(dr.update(t, C, acc_body, gyro));
    t += 0.005;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DeadReckoningLabFloor(benchmark::State& state) {
  runDr(state, sins::dr::builtinProfile("lab floor").profile.params);
}
BENCHMARK(BM_DeadReckoningLabFloor);

void BM_DeadReckoningArticleNavOffset(benchmark::State& state) {
  auto p = sins::dr::builtinProfile("lab floor").profile.params;
  p.baseline_model = sins::dr::BaselineModel::kNavOffset;
  runDr(state, p);
}
BENCHMARK(BM_DeadReckoningArticleNavOffset);

void BM_DeadReckoningShoeDetectorW20(benchmark::State& state) {
  auto p = sins::dr::builtinProfile("foot-mounted").profile.params;
  p.detector.window_samples = 20;
  runDr(state, p);
}
BENCHMARK(BM_DeadReckoningShoeDetectorW20);

}  // namespace
