// The whole per-sample pipeline (core/pipeline FusionPipeline: calibration -> AHRS -> dead
// reckoning), as the headless fuse and the GUI worker run it, on the simulator's chair circle at
// the device's top rates (2 kHz IMU, 100 Hz magnetometer). One iteration fuses the whole 30 s run
// from a fresh pipeline (alignment rest included), so the figure is the real mix of samples.
// Target: >= 500,000 IMU samples/s on one core, i.e. >= 250x the real time of a 2 kHz IMU.
// Counters are rates over CPU time (the machine is shared): samples_per_s and x_realtime_2kHz.
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <cstddef>

#include "core/pipeline/fusion_pipeline.hpp"
#include "core/sim/simulator.hpp"

namespace {

using namespace sins;

constexpr double kImuRateHz = 2000.0;

const sim::Recording& chairCircle2kHz() {
  static const sim::Recording rec = [] {
    sim::ScenarioConfig scenario = sim::scenarioDefaults("chair-circle");
    scenario.duration_s = 30.0;
    scenario.laps = 0.0;  // keep driving until the end
    sim::DeviceConfig device;
    device.dec_rate = 0;  // 2000 SPS
    device.mag.rate_hz = 100.0;
    return sim::simulate(scenario, device, 42);
  }();
  return rec;
}

// The calibration the fit would find: W = soft_iron^-1, b = hard iron.
calib::MagCalibration trueCalibration(const sim::Recording& rec) {
  calib::MagCalibration cal;
  cal.soft_iron_W = rec.errors.mag.soft_iron.ldlt().solve(Eigen::Matrix3d::Identity());
  cal.hard_iron_uT = rec.errors.mag.hard_iron_uT;
  cal.field_uT = rec.errors.field_world_uT.norm();
  return cal;
}

void runPipeline(benchmark::State& state, ahrs::AhrsMode mode) {
  const sim::Recording& rec = chairCircle2kHz();
  if (!rec.ok) {
    state.SkipWithError(rec.error.c_str());
    return;
  }
  pipeline::PipelineParams params;
  params.ahrs.mode = mode;
  params.mag_calibration = trueCalibration(rec);
  std::size_t aligned_runs = 0;
  for (auto _ : state) {
    pipeline::FusionPipeline fusion(params);
    std::size_t m = 0;
    for (const ImuSample& imu : rec.imu) {
      // Magnetometer samples up to this IMU time first, as the headless fuse interleaves them.
      for (; m < rec.mag.size() && rec.mag[m].t_s <= imu.t_s; ++m)
        fusion.processMag(rec.mag[m]);
      benchmark::DoNotOptimize(fusion.processImu(imu));
    }
    aligned_runs += fusion.drActive() ? 1 : 0;
  }
  const double samples =
      static_cast<double>(state.iterations()) * static_cast<double>(rec.imu.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
  state.counters["samples_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
  state.counters["x_realtime_2kHz"] =
      benchmark::Counter(samples / kImuRateHz, benchmark::Counter::kIsRate);
  // 1 when every run aligned and dead-reckoned (otherwise the figure would miss the DR cost).
  state.counters["dr_active"] =
      static_cast<double>(aligned_runs) / static_cast<double>(state.iterations());
}

void BM_PipelineSeed2kHz(benchmark::State& state) {
  runPipeline(state, ahrs::AhrsMode::kSeed);
}
void BM_PipelineMekf2kHz(benchmark::State& state) {
  runPipeline(state, ahrs::AhrsMode::kMekf);
}
BENCHMARK(BM_PipelineSeed2kHz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineMekf2kHz)->Unit(benchmark::kMillisecond);

}  // namespace
