// Baseline models on hand-made zero-velocity data.
#include <gtest/gtest.h>

#include <random>

#include "core/dr/baseline_estimator.hpp"
#include "core/math/rotation.hpp"

namespace sins::dr {
namespace {

Eigen::Matrix3d yaw(double deg) {
  return dcmFromEuler({0.0, 0.0, deg * kDegToRad});
}

TEST(DrBaselineModel, BodyBiasIsLearntFromTwoHeadingsAndFollowsTheNextTurn) {
  // a_n0 was averaged at heading 0 (C_ref = I), so at rest a_n = (C - I) b + d. Rest at 90 and
  // 180 deg with noise makes b_x, b_y observable; the baseline at an unseen heading (270 deg) is
  // then predicted without any sample there.
  DeadReckoningParams p;
  p.baseline_model = BaselineModel::kBodyBias;
  BaselineState s = makeBaselineState(p);
  s.C_ref_nav_body = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d b(0.03, -0.05, 0.0);
  const Eigen::Vector3d d(0.004, 0.002, 0.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, p.baseline_sample_noise_m_s2);
  for (const double heading : {0.0, 90.0, 180.0}) {
    const Eigen::Matrix3d C = yaw(heading);
    for (int i = 0; i < 400; ++i) {  // 2 s at 200 Hz
      predictBaseline(s, p, 0.005);
      const Eigen::Vector3d y =
          (C - s.C_ref_nav_body) * b + d + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      updateBaseline(s, p, 0.005, C, y);
    }
  }
  EXPECT_NEAR(s.x(0), b.x(), 2e-3);
  EXPECT_NEAR(s.x(1), b.y(), 2e-3);
  const Eigen::Matrix3d C270 = yaw(270.0);
  const Eigen::Vector3d expected = (C270 - Eigen::Matrix3d::Identity()) * b + d;
  EXPECT_LT((baselineNav(s, p, C270) - expected).head<2>().norm(), 3e-3);
  // The article's plain offset would still say the 180 deg value: off by |(C270 - C180) b|.
  EXPECT_GT(((C270 - yaw(180.0)) * b).norm(), 0.08);
  // Covariance stays symmetric and positive.
  EXPECT_LT((s.P - s.P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT(s.P.ldlt().vectorD().minCoeff(), 0.0);
}

TEST(DrBaselineModel, NavOffsetForgets) {
  // Forgetting 0.5 per s: after 1 s of samples of 0.1 the estimate is 0.1 * (1 - 0.5) = 0.05.
  DeadReckoningParams p;
  p.baseline_model = BaselineModel::kNavOffset;
  p.baseline_forgetting_per_s = 0.5;
  BaselineState s = makeBaselineState(p);
  for (int i = 0; i < 200; ++i) {
    updateBaseline(s, p, 0.005, Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, 0, 0));
  }
  EXPECT_NEAR(baselineNav(s, p, yaw(45)).x(), 0.05, 1e-9);
}

}  // namespace
}  // namespace sins::dr
