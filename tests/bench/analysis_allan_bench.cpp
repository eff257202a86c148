// Overlapping Allan deviation of an 8-hour capture at 200 Hz (5.76 M samples per axis) for all
// six axes: the issue asks for seconds, not minutes. One white-noise axis is analysed six times
// (the cost does not depend on the values), which keeps the benchmark's memory at ~100 MB.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/analysis/allan.hpp"
#include "core/analysis/allan_readoff.hpp"

namespace {

const std::vector<double>& eightHourAxis() {
  static const std::vector<double> x = [] {
    std::vector<double> v(static_cast<std::size_t>(8 * 3600 * 200));
    std::mt19937 rng(1);
    std::normal_distribution<double> gauss(0.0, 1e-3);
    for (double& s : v)
      s = 0.01 + gauss(rng);
    return v;
  }();
  return x;
}

void BM_AllanSixAxes8h200Hz(benchmark::State& state) {
  const std::vector<double>& x = eightHourAxis();
  std::size_t taus = 0;
  for (auto _ : state) {
    for (int axis = 0; axis < 6; ++axis) {
      const sins::analysis::AllanCurve c = sins::analysis::overlappingAllanDeviation(x, 0.005);
      benchmark::DoNotOptimize(sins::analysis::readOffNoise(c).white.value);
      taus = c.points.size();
    }
  }
  state.counters["tau_per_axis"] = static_cast<double>(taus);
  state.SetItemsProcessed(state.iterations() * 6 * static_cast<std::int64_t>(x.size()));
}
BENCHMARK(BM_AllanSixAxes8h200Hz)->Unit(benchmark::kMillisecond);

}  // namespace
