// The calibration on the simulator's calibration-tumble (core/sim), with the worst-case
// hard and soft iron. The simulator's model is m_sensor = A * B_body + b with A = W_true^-1.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cstdio>

#include "core/calib/mag_calibration.hpp"
#include "core/calib_cloud.hpp"
#include "core/sim/simulator.hpp"

namespace sins::calib {
namespace {

TEST(CalibSim, CalibrationTumbleMeetsAcceptanceNumbers) {
  const test::CloudTruth truth = test::harshTruth();
  sim::ScenarioConfig scenario = sim::scenarioDefaults("calibration-tumble");
  scenario.field_uT = truth.field_uT;
  sim::DeviceConfig device;
  device.mag.hard_iron_uT = truth.b_uT;
  device.mag.soft_iron = truth.W.ldlt().solve(Eigen::Matrix3d::Identity());
  device.mag.noise_rms_nT = 15.0;
  const sim::Recording rec = sim::simulate(scenario, device, 2024);
  if (!rec.ok && rec.error.find("not implemented") != std::string::npos) {
    GTEST_SKIP() << rec.error;  // the tumble is not on main yet
  }
  ASSERT_TRUE(rec.ok) << rec.error;
  ASSERT_GE(rec.mag.size(), 1000u);

  std::vector<Eigen::Vector3d> mag, acc;
  std::size_t j = 0;
  for (const auto& m : rec.mag) {  // pair each mag sample with the nearest IMU sample
    while (j + 1 < rec.imu.size() &&
           std::abs(rec.imu[j + 1].t_s - m.t_s) <= std::abs(rec.imu[j].t_s - m.t_s)) {
      ++j;
    }
    mag.push_back(m.mag_sensor_uT);
    acc.push_back(rec.imu[j].acc_body_m_s2);
  }
  MagCalibrationParams params;
  params.reference_field_uT = truth.field_uT;
  const MagCalibrationResult r = calibrateMagnetometer(mag, params, acc);
  ASSERT_TRUE(r.ok) << r.error;
  const double offset_error = (r.calibration.hard_iron_uT - truth.b_uT).norm();
  const double w_error = test::relativeFrobenius(r.calibration.soft_iron_W, truth.W);
  std::printf(
      "[ metrics  ] sim tumble: %zu points, model %s, offset error %.4f uT (1 sigma "
      "%.4f), W error %.4f %%, |m| std/mean %.4f %%, gaps %.0f %%, wobble %.2f %%, "
      "dip %.2f +- %.2f deg, outliers %zu\n",
      mag.size(), magModelName(r.calibration.model), offset_error,
      r.metrics.hard_iron_sigma_uT.norm(), 100.0 * w_error, r.metrics.variance_percent,
      r.metrics.gaps_percent, r.metrics.wobble_percent, r.metrics.dip_angle_mean_deg,
      r.metrics.dip_angle_std_deg, r.metrics.outlier_count);
  EXPECT_EQ(r.calibration.model, MagModel::kFull) << r.model_reason;
  EXPECT_LT(offset_error, 0.1);
  EXPECT_LT(w_error, 0.005);
  EXPECT_LT(r.metrics.variance_percent, 0.1);
  EXPECT_NEAR(r.metrics.dip_angle_mean_deg, scenario.inclination_deg, 1.0);
}

}  // namespace
}  // namespace sins::calib
