#include "core/math/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/types/samples.hpp"

namespace sins {
namespace {

constexpr double kTol = 1e-12;

TEST(Rotation, QuaternionOfNinetyDegreeYawMapsBodyXToNavY) {
  // q = [cos 45°, 0, 0, sin 45°]: a +90° rotation about z.
  const double h = std::sqrt(0.5);
  const Quat q_nav_body(h, 0.0, 0.0, h);
  const Eigen::Matrix3d C = dcmFromQuat(q_nav_body);
  Eigen::Matrix3d expected;
  expected << 0, -1, 0,  //
      1, 0, 0,           //
      0, 0, 1;
  EXPECT_TRUE(C.isApprox(expected, kTol)) << C;
  EXPECT_TRUE((C * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), kTol));
}

TEST(Rotation, HandComputedDcmOfThirtyDegreeRoll) {
  const double c = std::cos(30.0 * kDegToRad), s = std::sin(30.0 * kDegToRad);
  const Quat q(std::cos(15.0 * kDegToRad), std::sin(15.0 * kDegToRad), 0.0, 0.0);
  Eigen::Matrix3d expected;
  expected << 1, 0, 0,  //
      0, c, -s,         //
      0, s, c;
  EXPECT_TRUE(dcmFromQuat(q).isApprox(expected, kTol));
  const EulerZyx e = eulerFromDcm(expected);
  EXPECT_NEAR(e.roll_rad, 30.0 * kDegToRad, kTol);
  EXPECT_NEAR(e.pitch_rad, 0.0, kTol);
  EXPECT_NEAR(e.yaw_rad, 0.0, kTol);
}

TEST(Rotation, EulerRoundTripAndQuaternionFromDcm) {
  const EulerZyx e{0.3, -0.7, 2.5};
  const Eigen::Matrix3d C = dcmFromEuler(e);
  const EulerZyx back = eulerFromDcm(C);
  EXPECT_NEAR(back.roll_rad, e.roll_rad, kTol);
  EXPECT_NEAR(back.pitch_rad, e.pitch_rad, kTol);
  EXPECT_NEAR(back.yaw_rad, e.yaw_rad, kTol);
  const Quat q = quatFromDcm(C);
  EXPECT_GE(q.w(), 0.0);
  EXPECT_TRUE(dcmFromQuat(q).isApprox(C, kTol));
}

TEST(Rotation, WxyzOrderIsScalarFirst) {
  const Quat q(0.1, 0.2, 0.3, 0.4);
  const Eigen::Vector4d v = quatToWxyz(q);
  EXPECT_EQ(v, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
  EXPECT_EQ(quatFromWxyz(v).coeffs(), q.coeffs());
}

TEST(Rotation, OmegaMatrixMatchesHamiltonProductWithBodyRate) {
  const Quat q = Quat(0.9, 0.1, -0.3, 0.2).normalized();
  const Eigen::Vector3d w(0.4, -1.2, 2.0);
  const Quat product = q * Quat(0.0, w.x(), w.y(), w.z());
  const Eigen::Vector4d expected = 0.5 * quatToWxyz(product);
  EXPECT_TRUE((0.5 * omegaMatrix(w) * quatToWxyz(q)).isApprox(expected, kTol));
}

TEST(Rotation, RotationVectorRoundTripAndSmallAngles) {
  const Eigen::Vector3d r(0.5, -1.0, 2.0);
  EXPECT_TRUE(rotationVectorFromQuat(quatFromRotationVector(r)).isApprox(r, 1e-12));
  const Eigen::Vector3d tiny(1e-14, -2e-14, 3e-14);
  EXPECT_TRUE(rotationVectorFromQuat(quatFromRotationVector(tiny)).isApprox(tiny, 1e-9));
  EXPECT_NEAR(angleBetween(Quat::Identity(), quatFromRotationVector(r)), r.norm(), 1e-12);
}

TEST(Rotation, SkewIsCrossProduct) {
  const Eigen::Vector3d a(1, 2, 3), b(-4, 5, 0.5);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b), kTol));
}

}  // namespace
}  // namespace sins
