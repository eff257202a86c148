// AHRS cost per IMU sample for each mode, on issue 26's input: 2,000,000 samples of a synthetic
// 2 kHz rotation (3 s at rest for the alignment, then a turn about up with a rocking tilt), the
// magnetometer on every sample or at 100 Hz, so every gate and update path runs. The moving part
// is one period of the motion (whole turns and rocks), repeated with a time offset so the stream
// is seamless and needs no 2 M samples of memory. The ns/sample figure is the CPU column divided
// by the iterations (or 1e9 / items_per_second). SINS_AHRS_BENCH_SAMPLES=N runs N samples instead
// (e.g. a short run under valgrind --tool=callgrind).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "core/ahrs/ahrs.hpp"

namespace {

using namespace sins;
using namespace sins::ahrs;

constexpr double kImuRate_Hz = 2000.0;
constexpr int kRestSamples = 6000;     // 3 s: the alignment window
constexpr int kPeriodSamples = 40000;  // 20 s: two turns and four rocks

benchmark::IterationCount samplesPerRun() {
  const char* env = std::getenv("SINS_AHRS_BENCH_SAMPLES");
  const long long n = env != nullptr ? std::atoll(env) : 0;
  return n > 0 ? n : 2000000;
}

struct Input {
  std::vector<ImuSample> imu;  // rest, then one period of the motion
  std::vector<MagSample> mag;  // mag[i] belongs to imu[i]
};

/// q_nav_body(t) = Rz(psi(t)) Rx(theta(t)): psi = 2 pi t / 10 s, theta = 0.5 sin(2 pi t / 5 s);
/// body rate = Rx(theta)^T [0 0 psi'] + [theta' 0 0].
const Input& input() {
  static const Input in = [] {
    Input r;
    const double dt = 1.0 / kImuRate_Hz;
    const double two_pi = 2.0 * std::numbers::pi;
    const Eigen::Vector3d field_nav = 50.0 * Eigen::Vector3d(0, 0.5, -0.8660254037844386);
    const Eigen::Vector3d gravity_nav(0, 0, kStandardGravity_m_s2);
    for (int i = 0; i < kRestSamples + kPeriodSamples; ++i) {
      const double t = i * dt;
      const double tm = i < kRestSamples ? 0.0 : t - kRestSamples * dt;
      const bool moving = i >= kRestSamples;
      const double psi_rate = moving ? two_pi / 10.0 : 0.0;
      const double psi = psi_rate * tm;
      const double theta = 0.5 * std::sin(two_pi * tm / 5.0);
      const double theta_rate = moving ? 0.5 * two_pi / 5.0 * std::cos(two_pi * tm / 5.0) : 0.0;
      const Quat q_x(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()));
      const Quat q = Quat(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) * q_x;
      ImuSample s;
      s.t_s = t;
      s.gyro_body_rad_s =
          q_x.conjugate() * Eigen::Vector3d(0, 0, psi_rate) + Eigen::Vector3d(theta_rate, 0, 0);
      s.acc_body_m_s2 = q.conjugate() * gravity_nav;
      r.imu.push_back(s);
      r.mag.push_back(MagSample{t, q.conjugate() * field_nav});
    }
    return r;
  }();
  return in;
}

/// One iteration = one IMU sample; mag_every: a magnetometer sample on every mag_every-th one.
void runMode(benchmark::State& state, AhrsMode mode, int mag_every) {
  const Input& in = input();
  AhrsParams p;
  p.mode = mode;
  Ahrs ahrs(p);
  // Align first (outside the timed loop), then cycle through the moving period.
  std::size_t i = 0;
  for (; i < kRestSamples; ++i) {
    if (i % mag_every == 0)
      ahrs.updateMag(in.mag[i]);
    ahrs.updateImu(in.imu[i]);
  }
  double t_offset = 0.0;
  std::size_t n = i;  // samples since the start, for the magnetometer rate
  for (auto _ : state) {
    if (i == in.imu.size()) {
      i = kRestSamples;
      t_offset += kPeriodSamples / kImuRate_Hz;
    }
    if (n % mag_every == 0) {
      MagSample m = in.mag[i];
      m.t_s += t_offset;
      ahrs.updateMag(m);
    }
    ImuSample s = in.imu[i];
    s.t_s += t_offset;
    benchmark::DoNotOptimize(ahrs.updateImu(s));
    ++i;
    ++n;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["mag_used"] = static_cast<double>(ahrs.counters().mag_used);
  state.counters["acc_used"] = static_cast<double>(ahrs.counters().acc_used);
}

void BM_AhrsMekfMagEverySample(benchmark::State& state) {
  runMode(state, AhrsMode::kMekf, 1);
}
BENCHMARK(BM_AhrsMekfMagEverySample)->Iterations(samplesPerRun());

void BM_AhrsMekfMag100Hz(benchmark::State& state) {
  runMode(state, AhrsMode::kMekf, 20);
}
BENCHMARK(BM_AhrsMekfMag100Hz)->Iterations(samplesPerRun());

void BM_AhrsSeedMagEverySample(benchmark::State& state) {
  runMode(state, AhrsMode::kSeed, 1);
}
BENCHMARK(BM_AhrsSeedMagEverySample)->Iterations(samplesPerRun());

void BM_AhrsSeedMag100Hz(benchmark::State& state) {
  runMode(state, AhrsMode::kSeed, 20);
}
BENCHMARK(BM_AhrsSeedMag100Hz)->Iterations(samplesPerRun());

}  // namespace
