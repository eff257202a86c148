// Cost of one track CSV row (`fuse --out`, app/headless/track_writer.cpp) per IMU sample, on rows
// that change every sample like a real track (attitude turning, position growing).
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/headless/track_writer.hpp"

namespace {

using namespace sins;

std::vector<pipeline::FusionSample> trackSamples() {
  std::vector<pipeline::FusionSample> v(4096);
  for (std::size_t i = 0; i < v.size(); ++i) {
    pipeline::FusionSample& s = v[i];
    const double t = 1000.0 + static_cast<double>(i) / 2000.0;
    s.t_s = t;
    s.dr_active = true;
    ahrs::AhrsOutput& a = s.ahrs;
    a.aligned = true;
    a.q_nav_body = Quat(Eigen::AngleAxisd(0.7 * t, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
    a.C_nav_body = a.q_nav_body.toRotationMatrix();
    a.euler = eulerFromDcm(a.C_nav_body);
    a.gyro_bias_rad_s = Eigen::Vector3d(1.2e-4, -3.4e-5, 2.1e-4) * std::cos(0.01 * t);
    a.acc_used = true;
    a.mag_gate = i % 20 == 0 ? ahrs::GateDecision::kUsed : ahrs::GateDecision::kNoSample;
    s.dr.pos_nav_m = Eigen::Vector3d(12.5 * std::sin(0.1 * t), -7.25 * t / 1000.0, 0.01 * i);
    s.dr.vel_nav_m_s = Eigen::Vector3d(1.25 * std::cos(0.1 * t), -0.00725, 0.0);
    s.dr.zupt_rules = static_cast<std::uint8_t>(i % 3);
  }
  return v;
}

void BM_TrackCsvRow(benchmark::State& state) {
  const std::vector<pipeline::FusionSample> samples = trackSamples();
  std::string out;
  out.reserve(std::size_t{1} << 21);
  std::size_t i = 0;
  for (auto _ : state) {
    headless::appendTrackRow(out, samples[i]);
    i = (i + 1) % samples.size();
    if (out.size() >= (std::size_t{1} << 20))  // as OutputFile's 1 MiB blocks
      out.clear();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackCsvRow);

}  // namespace
