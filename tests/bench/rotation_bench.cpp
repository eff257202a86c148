// Rotation helpers: the per-sample cost the filters pay for conversions.
#include <benchmark/benchmark.h>

#include "core/math/rotation.hpp"

namespace {

void BM_DcmFromQuat(benchmark::State& state) {
  sins::Quat q = sins::Quat(0.9, 0.1, -0.3, 0.2).normalized();
  for (auto _ : state) {
    benchmark::DoNotOptimize(sins::dcmFromQuat(q));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DcmFromQuat);

}  // namespace
