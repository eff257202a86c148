// Magnetometer-to-IMU alignment on a simulated board with a known mounting: the magnetometer is
// turned 90 deg in the board plane (body x = sensor +y, body y = sensor -x: a swapped and a
// negated axis) and tilted by a few degrees; it also has hard and soft iron, so the whole chain
// (calibration, then alignment from the calibrated field) is exercised.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/calib/axis_map.hpp"
#include "core/calib/mag_alignment.hpp"
#include "core/calib/mag_calibration.hpp"
#include "core/calib_cloud.hpp"
#include "core/sim/simulator.hpp"
#include "core/types/samples.hpp"

namespace sins::calib {
namespace {

struct Board {
  Eigen::Matrix3d axis_map;   ///< body <- sensor wiring
  Eigen::Matrix3d alignment;  ///< small mounting rotation
  Eigen::Matrix3d rotation() const { return alignment * axis_map; }
};

Board simulatedBoard() {
  Board b;
  std::string error;
  b.axis_map = *parseAxisMap("+y,-x,+z", &error);
  b.alignment = (Eigen::AngleAxisd(3.0 * kDegToRad, Eigen::Vector3d::UnitX()) *
                 Eigen::AngleAxisd(-2.0 * kDegToRad, Eigen::Vector3d::UnitY()) *
                 Eigen::AngleAxisd(4.0 * kDegToRad, Eigen::Vector3d::UnitZ()))
                    .toRotationMatrix();
  return b;
}

struct Capture {
  std::vector<Eigen::Vector3d> mag_raw_uT;
  std::vector<Eigen::Vector3d> acc_body_m_s2;
};

// 400 still poses of random attitude, 10 samples each; NED field with dip 60 deg.
Capture capture(const Board& board, const test::CloudTruth& iron, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> mag_noise(0.0, 0.1), acc_noise(0.0, 0.01);
  const double dip = 60.0 * kDegToRad;
  const Eigen::Vector3d field_nav =
      iron.field_uT * Eigen::Vector3d(std::cos(dip), 0, std::sin(dip));
  const Eigen::Vector3d force_nav(0, 0, -9.80665);  // specific force at rest (NED: up)
  Capture c;
  for (int pose = 0; pose < 400; ++pose) {
    const Eigen::Quaterniond q_nav_body(Eigen::Vector4d::NullaryExpr([&](Eigen::Index) {
                                          return std::normal_distribution<double>(0.0, 1.0)(rng);
                                        }).normalized());
    const Eigen::Matrix3d C_body_nav = q_nav_body.toRotationMatrix().transpose();
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d m_sensor = board.rotation().transpose() * (C_body_nav * field_nav);
      const Eigen::Vector3d raw = iron.W.ldlt().solve(m_sensor) + iron.b_uT;
      c.mag_raw_uT.push_back(raw + Eigen::Vector3d(mag_noise(rng), mag_noise(rng), mag_noise(rng)));
      c.acc_body_m_s2.push_back(C_body_nav * force_nav +
                                Eigen::Vector3d(acc_noise(rng), acc_noise(rng), acc_noise(rng)));
    }
  }
  return c;
}

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * kRadToDeg;
}

MagAlignmentResult calibrateThenAlign(const Capture& c, const Eigen::Matrix3d& given_map) {
  const MagCalibrationResult cal = calibrateMagnetometer(c.mag_raw_uT);
  EXPECT_TRUE(cal.ok && cal.acceptance.accepted) << cal.error;
  std::vector<Eigen::Vector3d> m_sensor;
  for (const auto& raw : c.mag_raw_uT) {
    m_sensor.push_back(cal.calibration.applyInSensorFrame(raw));
  }
  return estimateMagAlignment(m_sensor, c.acc_body_m_s2, given_map);
}

TEST(CalibAlignment, AxisMapTextRoundTripsAndRejectsNonsense) {
  std::string error;
  const auto P = parseAxisMap("+y,-x,+z", &error);
  ASSERT_TRUE(P.has_value()) << error;
  EXPECT_EQ(*P * Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(2, -1, 3));
  EXPECT_EQ(axisMapText(*P), "+y,-x,+z");
  EXPECT_EQ(axisMapText(Eigen::Matrix3d::Identity()), "+x,+y,+z");
  for (const char* bad : {"+x,+x,+z", "x,y,z", "+x,+y", "+x,+y,+z,+x", "+a,+y,+z", ""}) {
    EXPECT_FALSE(parseAxisMap(bad, &error).has_value()) << bad;
    EXPECT_NE(error.find("e.g. \"+y,-x,+z\""), std::string::npos);
  }
  for (const char* mirror : {"+y,-x,-z", "-x,+y,+z", "+y,+x,+z"}) {
    EXPECT_FALSE(parseAxisMap(mirror, &error).has_value()) << mirror;
    EXPECT_NE(error.find("mirror image"), std::string::npos) << error;
  }
  EXPECT_TRUE(parseAxisMap("+y,+x,-z", &error).has_value()) << error;  // turned over
}

TEST(CalibAlignment, SimulatedBoardRotationIsRecoveredAndTheSwappedAxisDetected) {
  const Board board = simulatedBoard();
  const Capture c = capture(board, test::harshTruth(), 7);
  // The user gave no axis map (identity): wrong for this board.
  const MagAlignmentResult r = calibrateThenAlign(c, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(r.ok) << r.error;
  std::printf("[ metrics  ] %s; rotation error %.4f deg\n", r.message.c_str(),
              angleDeg(r.rotation_body_sensor, board.rotation()));
  EXPECT_FALSE(r.given_map_fits);
  EXPECT_EQ(axisMapText(r.axis_map_body_sensor), "+y,-x,+z");
  EXPECT_NE(r.message.find("axis map +x,+y,+z does not fit"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("wired as +y,-x,+z"), std::string::npos) << r.message;
  EXPECT_LT(angleDeg(r.alignment_body, board.alignment), 0.2);
  EXPECT_LT(angleDeg(r.rotation_body_sensor, board.rotation()), 0.2);
  EXPECT_NEAR(r.dip_deg, 60.0, 0.2);
  EXPECT_GT(r.given_residual_deg, 10.0);
  EXPECT_LT(r.residual_deg, 0.5);
  // The 1-sigma values are small and not zero; the true error is within a few of them (the
  // samples of one pose are not independent, so they are optimistic).
  EXPECT_GT(r.alignment_sigma_deg.minCoeff(), 0.0);
  EXPECT_LT(r.alignment_sigma_deg.maxCoeff(), 0.1);

  // With the right axis map it fits and only the mounting rotation remains.
  const MagAlignmentResult right = calibrateThenAlign(c, board.axis_map);
  ASSERT_TRUE(right.ok) << right.error;
  EXPECT_TRUE(right.given_map_fits) << right.message;
  EXPECT_NEAR(right.alignment_angle_deg, Eigen::AngleAxisd(board.alignment).angle() * kRadToDeg,
              0.2);
}

// The project's simulator: every ADIS16470 / RM3100 error, a tumble with stops, and a mounting
// misalignment of the magnetometer (2, -1.5, 3 deg rotation vector, body -> mag axes).
TEST(CalibAlignment, SimulatedTumbleMisalignmentIsRecovered) {
  sim::DeviceConfig device;
  device.mag.misalignment_deg = Eigen::Vector3d(2.0, -1.5, 3.0);
  sim::ScenarioConfig scenario = sim::scenarioDefaults("calibration-tumble");
  scenario.poses = 100;
  scenario.tumble_stop_s = 0.5;
  scenario.duration_s = 150.0;
  const sim::Recording rec = sim::simulate(scenario, device, 11);
  ASSERT_TRUE(rec.ok) << rec.error;
  std::vector<Eigen::Vector3d> mag, acc;
  std::size_t k = 0;
  for (const MagSample& m : rec.mag) {
    while (k + 1 < rec.imu.size() && rec.imu[k + 1].t_s <= m.t_s) {
      ++k;
    }
    mag.push_back(m.mag_sensor_uT);
    acc.push_back(rec.imu[k].acc_body_m_s2);
  }
  const MagCalibrationResult cal = calibrateMagnetometer(mag, {}, acc);
  ASSERT_TRUE(cal.ok && cal.acceptance.accepted) << cal.error;
  std::vector<Eigen::Vector3d> m_sensor;
  for (const auto& m : mag) {
    m_sensor.push_back(cal.calibration.applyInSensorFrame(m));
  }
  const MagAlignmentResult r = estimateMagAlignment(m_sensor, acc, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(r.ok) << r.error;
  const Eigen::Matrix3d truth = rec.errors.mag.R_mag_body.transpose();  // body <- sensor
  std::printf("[ metrics  ] sim tumble: %s; error %.3f deg\n", r.message.c_str(),
              angleDeg(r.alignment_body, truth));
  EXPECT_TRUE(r.given_map_fits);
  EXPECT_EQ(r.axis_map_body_sensor, Eigen::Matrix3d::Identity());
  EXPECT_LT(angleDeg(r.alignment_body, truth), 0.2);
}

TEST(CalibAlignment, TooFewStillSamplesIsAnError) {
  const Capture c = capture(simulatedBoard(), test::harshTruth(), 8);
  const std::span<const Eigen::Vector3d> mag(c.mag_raw_uT.data(), 30);
  const std::span<const Eigen::Vector3d> acc(c.acc_body_m_s2.data(), 30);
  const MagAlignmentResult r = estimateMagAlignment(mag, acc, Eigen::Matrix3d::Identity());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("only 30 still samples"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace sins::calib
