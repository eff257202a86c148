// AHRS cost per IMU sample for each mode (target >= 1,000,000 samples/s on one core). The input is
// a synthetic 200 Hz rotation with a 50 Hz magnetometer, so every gate and update path runs.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/ahrs/ahrs.hpp"

namespace {

using namespace sins;
using namespace sins::ahrs;

struct Input {
  std::vector<ImuSample> imu;
  std::vector<MagSample> mag;  // mag[i] belongs to imu[i] when has_mag[i]
  std::vector<char> has_mag;
};

const Input& input() {
  static const Input in = [] {
    Input r;
    const double dt = 1.0 / 200.0;
    const Eigen::Vector3d field = 50.0 * Eigen::Vector3d(0, 0.5, -0.8660254037844386);
    Quat q = Quat::Identity();
    for (int i = 0; i < 20000; ++i) {
      const double t = i * dt;
      const Eigen::Vector3d w = t < 3.0
                                    ? Eigen::Vector3d::Zero().eval()
                                    : Eigen::Vector3d(0.5 * std::sin(t), 0.3, 0.4 * std::cos(t));
      q = (q * quatFromRotationVector(w * dt)).normalized();
      ImuSample s;
      s.t_s = t;
      s.gyro_body_rad_s = w;
      s.acc_body_m_s2 = q.conjugate() * Eigen::Vector3d(0, 0, kStandardGravity_m_s2);
      r.imu.push_back(s);
      r.mag.push_back(MagSample{t, q.conjugate() * field});
      r.has_mag.push_back(i % 4 == 0);
    }
    return r;
  }();
  return in;
}

void runMode(benchmark::State& state, AhrsMode mode) {
  const Input& in = input();
  AhrsParams p;
  p.mode = mode;
  Ahrs ahrs(p);
  // Align first (outside the timed loop), then cycle through the moving part.
  std::size_t i = 0;
  for (; i < 700; ++i) {
    if (in.has_mag[i])
      ahrs.updateMag(in.mag[i]);
    ahrs.updateImu(in.imu[i]);
  }
  double t_offset = 0.0;
  const double span = in.imu.back().t_s - in.imu[700].t_s + 0.005;
  for (auto _ : state) {
    if (i == in.imu.size()) {
      i = 700;
      t_offset += span;
    }
    if (in.has_mag[i]) {
      MagSample m = in.mag[i];
      m.t_s += t_offset;
      ahrs.updateMag(m);
    }
    ImuSample s = in.imu[i];
    s.t_s += t_offset;
    benchmark::DoNotOptimize(ahrs.updateImu(s));
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_AhrsSeed(benchmark::State& state) {
  runMode(state, AhrsMode::kSeed);
}
BENCHMARK(BM_AhrsSeed);

void BM_AhrsMekf(benchmark::State& state) {
  runMode(state, AhrsMode::kMekf);
}
BENCHMARK(BM_AhrsMekf);

}  // namespace
