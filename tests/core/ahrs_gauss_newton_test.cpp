// Gauss-Newton solution of the article's eq. 8 and the closed-form Wahba (SVD) reference.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/ahrs/vector_attitude.hpp"
#include "core/math/rotation.hpp"
#include "core/types/samples.hpp"

namespace sins::ahrs {
namespace {

Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Quat randomQuat(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  return quatFromRotationVector(randomUnit(rng) * u(rng));
}

const Eigen::Vector3d kUp(0, 0, 1);
const Eigen::Vector3d kField = Eigen::Vector3d(0, 0.5, -0.866).normalized();

TEST(AhrsGaussNewton, ConvergesExactlyFromAnyStartWithin90Degrees) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(0.0, 89.9 * kDegToRad);
  int worst_iterations = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Quat q_true = randomQuat(rng);
    const std::array<VectorObservation, 2> obs{
        VectorObservation{kUp, q_true.conjugate() * kUp, 1.0},
        VectorObservation{kField, q_true.conjugate() * kField, 1.0}};
    const Quat q_start = q_true * quatFromRotationVector(randomUnit(rng) * angle(rng));
    const GaussNewtonResult r = solveGaussNewton(obs, q_start, GaussNewtonOptions{20, 1e-10});
    ASSERT_TRUE(r.converged) << "trial " << trial;
    EXPECT_LT(rotationVectorFromQuat(q_true.conjugate() * r.q_nav_body).norm(), 1e-9)
        << "trial " << trial;
    EXPECT_LT(r.residual, 1e-15);
    worst_iterations = std::max(worst_iterations, r.iterations);
  }
  EXPECT_LE(worst_iterations, 20);
  RecordProperty("worst_iterations", worst_iterations);
}

TEST(AhrsGaussNewton, MatchesWahbaSvdOnNoisyVectors) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int trial = 0; trial < 200; ++trial) {
    const Quat q_true = randomQuat(rng);
    const Eigen::Vector3d a =
        q_true.conjugate() * kUp + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const Eigen::Vector3d m =
        q_true.conjugate() * kField + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const std::array<VectorObservation, 2> obs{VectorObservation{kUp, a, 1.0},
                                               VectorObservation{kField, m, 1.0}};
    const Quat q_wahba = solveWahbaSvd(obs);
    const GaussNewtonResult r = solveGaussNewton(obs, q_true, GaussNewtonOptions{30, 1e-12});
    ASSERT_TRUE(r.converged);
    EXPECT_LT(rotationVectorFromQuat(q_wahba.conjugate() * r.q_nav_body).norm(), 1e-7)
        << "trial " << trial;
    // Noisy vectors: a non-zero residual, and the solution is near (not at) the truth.
    EXPECT_GT(r.residual, 0.0);
    EXPECT_LT(angleBetween(r.q_nav_body, q_true), 10.0 * kDegToRad);
  }
}

TEST(AhrsGaussNewton, GravityOnlyKeepsHeadingOfTheStart) {
  // One vector: tilt is corrected with the minimal rotation; the rotation about gravity stays.
  const Quat q_true = quatFromRotationVector(Eigen::Vector3d(0.3, -0.2, 1.0));
  const Quat q_start = q_true * quatFromRotationVector(Eigen::Vector3d(0.05, 0.04, 0.0));
  const std::array<VectorObservation, 1> obs{VectorObservation{kUp, q_true.conjugate() * kUp, 1.0}};
  const GaussNewtonResult r = solveGaussNewton(obs, q_start, GaussNewtonOptions{});
  ASSERT_TRUE(r.converged);
  const Eigen::Vector3d up_est = r.q_nav_body.conjugate() * kUp;
  EXPECT_LT((up_est - q_true.conjugate() * kUp).norm(), 1e-9);
  // The correction is a pure tilt: the body-frame step has no component along gravity.
  const Eigen::Vector3d step = rotationVectorFromQuat(q_start.conjugate() * r.q_nav_body);
  EXPECT_LT(std::abs(step.dot(q_true.conjugate() * kUp)), 1e-9);
  EXPECT_GT(step.norm(), 0.01);
}

TEST(AhrsWahba, RecoversExactRotation) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Quat q_true = randomQuat(rng);
    const std::array<VectorObservation, 2> obs{
        VectorObservation{kUp, q_true.conjugate() * kUp, 1.0},
        VectorObservation{kField, q_true.conjugate() * kField, 1.0}};
    EXPECT_LT(rotationVectorFromQuat(q_true.conjugate() * solveWahbaSvd(obs)).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace sins::ahrs
