// Ground-truth consistency of the simulator's motions: integrating the noiseless gyro gives the
// truth attitude, double-integrating the noiseless specific force (minus gravity) gives the truth
// position; and the chair-circle respects the seed article's kinematic rules.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math/rotation.hpp"
#include "core/sim/simulator.hpp"

namespace sins::sim {
namespace {

struct IntegrationErrors {
  double max_attitude_rad = 0.0;
  double max_position_m = 0.0;
  double max_velocity_m_s = 0.0;
};

// Strapdown integration of noiseless samples seeded with the first truth sample: attitude by
// the exact rotation of the mid-interval rate (trapezoidal rate), velocity and position by the
// trapezoidal rule on the world-frame acceleration.
IntegrationErrors integrateAgainstTruth(const Recording& rec) {
  IntegrationErrors e;
  Quat q = rec.truth.front().q_world_body;
  Eigen::Vector3d v = rec.truth.front().vel_world_m_s;
  Eigen::Vector3d p = rec.truth.front().pos_world_m;
  Eigen::Vector3d a_prev = q * rec.imu.front().acc_body_m_s2 + gravityWorld();
  for (std::size_t i = 1; i < rec.imu.size(); ++i) {
    const double dt = rec.imu[i].t_s - rec.imu[i - 1].t_s;
    const Eigen::Vector3d w_mid =
        0.5 * (rec.imu[i].gyro_body_rad_s + rec.imu[i - 1].gyro_body_rad_s);
    q = (q * quatFromRotationVector(w_mid * dt)).normalized();
    const Eigen::Vector3d a = q * rec.imu[i].acc_body_m_s2 + gravityWorld();
    const Eigen::Vector3d v_new = v + 0.5 * (a + a_prev) * dt;
    p += 0.5 * (v + v_new) * dt;
    v = v_new;
    a_prev = a;
    const TruthSample& t = rec.truth[i];
    e.max_attitude_rad = std::max(e.max_attitude_rad, angleBetween(q, t.q_world_body));
    e.max_position_m = std::max(e.max_position_m, (p - t.pos_world_m).norm());
    e.max_velocity_m_s = std::max(e.max_velocity_m_s, (v - t.vel_world_m_s).norm());
  }
  return e;
}

DeviceConfig idealAt(std::uint16_t dec_rate) {
  DeviceConfig d = DeviceConfig::ideal();
  d.dec_rate = dec_rate;
  return d;
}

TEST(SimTruth, StaticReadsGravityAndField) {
  const Recording rec = simulate(scenarioDefaults("static"), DeviceConfig::ideal(), 1);
  ASSERT_TRUE(rec.ok) << rec.error;
  ASSERT_EQ(rec.imu.size(), 60u * 200u + 1u);
  EXPECT_NEAR(rec.imu[100].acc_body_m_s2.z(), kStandardGravity_m_s2, 1e-6);
  EXPECT_NEAR(rec.imu[100].acc_body_m_s2.head<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR(rec.imu[100].gyro_body_rad_s.norm(), 0.0, 1e-7);
  // Level, heading east: field (0, B cos I, -B sin I) with B = 50 µT, I = 60°.
  ASSERT_FALSE(rec.mag.empty());
  EXPECT_NEAR(rec.mag[10].mag_sensor_uT.x(), 0.0, 0.01);
  EXPECT_NEAR(rec.mag[10].mag_sensor_uT.y(), 25.0, 0.01);
  EXPECT_NEAR(rec.mag[10].mag_sensor_uT.z(), -50.0 * std::sin(60.0 * kDegToRad), 0.01);
}

TEST(SimTruth, ChairCircleIntegratesToTruth) {
  const Recording rec = simulate(scenarioDefaults("chair-circle"), idealAt(1), 1);  // 1 kHz
  ASSERT_TRUE(rec.ok) << rec.error;
  const IntegrationErrors e = integrateAgainstTruth(rec);
  std::printf("chair-circle 90 s @1 kHz: attitude %.3g rad, position %.3g m, velocity %.3g m/s\n",
              e.max_attitude_rad, e.max_position_m, e.max_velocity_m_s);
  EXPECT_LT(e.max_attitude_rad, 1e-6);
  EXPECT_LT(e.max_position_m, 1e-3);
  EXPECT_LT(e.max_velocity_m_s, 1e-4);
}

TEST(SimTruth, TumbleIntegratesToTruthAndCoversTheSphere) {
  const Recording rec = simulate(scenarioDefaults("calibration-tumble"), idealAt(1), 1);
  ASSERT_TRUE(rec.ok) << rec.error;
  const IntegrationErrors e = integrateAgainstTruth(rec);
  std::printf("calibration-tumble 60 s @1 kHz: attitude %.3g rad, position %.3g m\n",
              e.max_attitude_rad, e.max_position_m);
  EXPECT_LT(e.max_attitude_rad, 1e-6);
  EXPECT_LT(e.max_position_m, 1e-3);
  // Gravity direction in the body during the stops covers every octant of the sphere.
  int octants = 0;
  for (const auto& t : rec.truth)
    if (!t.moving) {
      const Eigen::Vector3d up = t.q_world_body.conjugate() * Eigen::Vector3d::UnitZ();
      octants |= 1 << ((up.x() > 0) + 2 * (up.y() > 0) + 4 * (up.z() > 0));
    }
  EXPECT_EQ(octants, 0xFF);
}

TEST(SimTruth, FigureEightIntegratesToTruth) {
  const Recording rec = simulate(scenarioDefaults("figure-eight"), idealAt(0), 1);
  ASSERT_TRUE(rec.ok) << rec.error;
  const IntegrationErrors e = integrateAgainstTruth(rec);
  std::printf("figure-eight 60 s @2 kHz: attitude %.3g rad, position %.3g m, velocity %.3g m/s\n",
              e.max_attitude_rad, e.max_position_m, e.max_velocity_m_s);
  EXPECT_LT(e.max_attitude_rad, 1e-6);
  EXPECT_LT(e.max_position_m, 2e-3);
  // It really rotates while translating, and comes to rest level at the end.
  double max_rate_while_translating = 0.0;
  for (const auto& t : rec.truth)
    if (t.vel_world_m_s.norm() > 0.1)
      max_rate_while_translating = std::max(max_rate_while_translating, t.omega_body_rad_s.norm());
  EXPECT_GT(max_rate_while_translating, 0.5);
  EXPECT_FALSE(rec.truth.back().moving);
  EXPECT_NEAR(rec.imu.back().acc_body_m_s2.z(), kStandardGravity_m_s2, 1e-5);
}

TEST(SimTruth, ChairCircleFollowsSeedRules) {
  ScenarioConfig cfg = scenarioDefaults("chair-circle");
  const Recording rec = simulate(cfg, idealAt(9), 1);
  ASSERT_TRUE(rec.ok) << rec.error;
  double max_acc = 0.0, max_rate_while_translating = 0.0;
  for (const auto& t : rec.truth) {
    max_acc = std::max(max_acc, t.acc_world_m_s2.norm());
    if (t.vel_world_m_s.norm() > 1e-9)
      max_rate_while_translating = std::max(max_rate_while_translating, t.omega_body_rad_s.norm());
    EXPECT_NEAR(t.pos_world_m.z(), 0.0, 1e-12);
  }
  EXPECT_LE(max_acc, 1.0);
  EXPECT_GT(max_acc, 0.5);
  EXPECT_EQ(max_rate_while_translating, 0.0) << "turns only while stopped";
  // While translating, acceleration never stays within 0.05 m/s^2 for 0.5 s and velocity never
  // within 0.05 m/s for 2 s (200 Hz: 100 and 400 samples).
  auto longestRun = [&](auto value, double tol) {
    std::size_t longest = 0;
    for (std::size_t i = 0; i < rec.truth.size(); ++i) {
      if (rec.truth[i].vel_world_m_s.norm() < 1e-6)
        continue;
      std::size_t j = i;
      while (j + 1 < rec.truth.size() && rec.truth[j + 1].vel_world_m_s.norm() >= 1e-6 &&
             (value(rec.truth[j + 1]) - value(rec.truth[i])).norm() < tol)
        ++j;
      longest = std::max(longest, j - i);
    }
    return longest;
  };
  const std::size_t acc_run =
      longestRun([](const TruthSample& t) { return t.acc_world_m_s2; }, 0.05);
  const std::size_t vel_run =
      longestRun([](const TruthSample& t) { return t.vel_world_m_s; }, 0.05);
  std::printf("chair-circle: longest near-constant acceleration %.2f s, velocity %.2f s\n",
              acc_run / 200.0, vel_run / 200.0);
  EXPECT_LT(acc_run, 100u);
  EXPECT_LT(vel_run, 400u);
  // Starts at rest, ends a lap back at the start point.
  for (std::size_t i = 0; i < 2u * 200u; ++i)
    EXPECT_FALSE(rec.truth[i].moving);
  EXPECT_LT(rec.truth.back().pos_world_m.norm(), 1e-9);
  // The stops are the vertices of a regular 12-gon inscribed in the circle of radius 2 m; the
  // first chord heads east from the origin.
  const double half_angle = kPi / 12.0;
  const Eigen::Vector3d centre(2.0 * std::sin(half_angle), 2.0 * std::cos(half_angle), 0.0);
  double max_radius_error = 0.0;
  for (const auto& t : rec.truth)
    if (!t.moving)
      max_radius_error =
          std::max(max_radius_error, std::abs((t.pos_world_m - centre).norm() - 2.0));
  EXPECT_LT(max_radius_error, 1e-9);
}

}  // namespace
}  // namespace sins::sim
