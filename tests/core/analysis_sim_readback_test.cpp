// Done-when check on the simulator's `static` scenario (ADIS16470 model: ARW 0.34 deg/sqrt(h),
// gyro bias stability 8 deg/h, accel white noise 100 ug per sqrt(s)... see core/sim/device_config):
// the characterisation reads the configured figures back, ARW and VRW within 10 %, the bias
// stability within 25 %.
//
// Conventions, as the simulator defines them (core/sim/sensor_errors.cpp):
//  * accel "noise_density_ug_rt_hz" gives a per-sample sigma of density * sqrt(fs), i.e. it is
//    the Allan white-noise coefficient N (the VRW), not the one-sided density (= sqrt(2) N);
//  * "bias_instability" is the Allan floor (Gauss-Markov sigma = B / 0.617, whose Allan peak is
//    B), the datasheet convention. The IEEE B of the read-off is that floor / 0.664, so the floor
//    is what is compared here.
// The Gauss-Markov correlation times are set so the Allan curve has a flat floor at the
// configured level (with the default 100 s the white noise still lifts the bump and the gyro
// floor dips 20 % below it); 2 h at 50 Hz, 32-bit words (16-bit quantisation would dominate).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/analysis/characterization.hpp"
#include "core/sim/scenario.hpp"
#include "core/sim/simulator.hpp"

namespace sins::analysis {
namespace {

TEST(AnalysisSimReadback, StaticScenarioGivesBackConfiguredNoise) {
  sim::ScenarioConfig scenario = sim::scenarioDefaults("static");
  scenario.duration_s = 2.0 * 3600.0;
  sim::DeviceConfig device;
  device.dec_rate = 39;  // 50 Hz
  device.burst32 = true;
  device.mag.rate_hz = 1.0;  // not analysed; keeps the run short
  device.gyro.bias_corr_time_s = 35.0;
  device.accel.bias_corr_time_s = 300.0;
  const sim::Recording rec = sim::simulate(scenario, device, 7);
  ASSERT_TRUE(rec.ok) << rec.error;

  const Characterization c = characterize(rec.imu);
  ASSERT_TRUE(c.ok) << c.error;
  EXPECT_NEAR(c.static_analysis.sample_rate_hz, 50.0, 1e-6);

  const double arw = device.gyro.arw_deg_rt_h;
  const double vrw_ug_rt_s = device.accel.noise_density_ug_rt_hz;
  const double gyro_floor = device.gyro.bias_instability_deg_h;
  const double acc_floor = device.accel.bias_instability_ug;
  for (const AxisCharacterization& a : c.axes) {
    ASSERT_TRUE(a.noise.white.valid) << a.name << ": " << a.noise.white.note;
    ASSERT_TRUE(a.noise.bias_instability.valid) << a.name << ": " << a.noise.bias_instability.note;
    const double floor_si = a.noise.bias_instability.value * kBiasInstabilityFactor;
    const double white_ratio = a.gyro ? toDegPerSqrtHour(a.noise.white.value) / arw
                                      : toMicroG(a.noise.white.value) / vrw_ug_rt_s;
    const double floor_ratio =
        a.gyro ? toDegPerHour(floor_si) / gyro_floor : toMicroG(floor_si) / acc_floor;
    std::printf(
        "[sim readback] %s  white %.4f x configured  Allan floor %.4f x configured "
        "(tau %.0f s)\n",
        a.name.c_str(), white_ratio, floor_ratio, a.noise.bias_instability.tau_s);
    EXPECT_NEAR(white_ratio, 1.0, 0.10) << a.name;
    EXPECT_NEAR(floor_ratio, 1.0, 0.25) << a.name;
  }
  // The datasheet table compares the same Allan floor.
  EXPECT_NEAR(c.datasheet[kRowGyroBiasFloor].measured / gyro_floor, 1.0, 0.25);
  EXPECT_NEAR(c.datasheet[kRowAccBiasFloor].measured / acc_floor, 1.0, 0.25);
}

}  // namespace
}  // namespace sins::analysis
