// Magnetometer calibration fit time against point count (target <= 20 ms at 100,000 points,
// linear growth: the 10x10 normal matrix is accumulated in one pass, no design matrix).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/calib/mag_calibration.hpp"

namespace {

std::vector<Eigen::Vector3d> benchCloud(int n) {
  Eigen::Matrix3d W;
  W << 1.30, 0.10, -0.10, 0.10, 0.70, 0.10, -0.10, 0.10, 1.00;
  const Eigen::Matrix3d A = W.ldlt().solve(Eigen::Matrix3d::Identity());  // raw = A m + b
  const Eigen::Vector3d b(60.0, -45.0, 30.0);
  std::mt19937 rng(1234);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    pts.push_back(A * (50.0 * u) + b + 0.015 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  return pts;
}

// The whole calibration as the app runs it: auto model choice, outlier rejection, metrics.
void BM_CalibFit(benchmark::State& state) {
  const auto pts = benchCloud(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(sins::calib::calibrateMagnetometer(pts));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_CalibFit)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// The fit alone: a fixed model and no outlier rejection.
void BM_CalibFitFullNoRejection(benchmark::State& state) {
  const auto pts = benchCloud(static_cast<int>(state.range(0)));
  sins::calib::MagCalibrationParams params;
  params.model = sins::calib::MagModel::kFull;
  params.outlier_iterations = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sins::calib::calibrateMagnetometer(pts, params));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CalibFitFullNoRejection)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
