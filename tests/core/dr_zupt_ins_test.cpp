// The foot-mounted ZUPT INS on synthetic strides with known truth: a tilted sensor (mounted on
// a shoe), white noise and a gyro bias; strides out and back, stairs, a start in motion, and bad
// input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/dr/profile.hpp"
#include "core/dr/zupt_ins.hpp"
#include "core/math/rotation.hpp"

namespace sins::dr {
namespace {

constexpr double kRate_hz = 400.0;
constexpr double kSwing_s = 0.6;
constexpr double kStance_s = 0.4;
constexpr double kPeakAcc_m_s2 = 10.0;
/// Displacement of one swing with a = A sin(2 pi t / T) along the walking direction: A T^2 / 2pi.
const double kStride_m = kPeakAcc_m_s2 * kSwing_s * kSwing_s / (2.0 * kPi);

struct Sample {
  double t_s;
  Eigen::Vector3d acc_body_m_s2;
  Eigen::Vector3d gyro_body_rad_s;
};

/// A walk of strides along nav directions (unit vectors, z may rise for stairs), each a swing
/// then a stance, after `rest_s` of standing still; the sensor sits tilted on the shoe. During a
/// swing the foot pitches about the horizontal axis across the stride (SHOE sees a real swing
/// mostly through its rotation).
class WalkGenerator {
 public:
  explicit WalkGenerator(unsigned seed) : rng_(seed) {
    C_nav_body0_ = dcmFromEuler({15.0 * kDegToRad, -30.0 * kDegToRad, 40.0 * kDegToRad});
  }
  // A MEMS turn-on bias of about 1.5 deg/s: far above the noise, so only the spread of the rate
  // (not its energy) can tell that the sensor is at rest.
  Eigen::Vector3d gyro_bias_rad_s{0.02, -0.015, 0.01};
  double acc_sigma_m_s2 = 0.02;
  double gyro_sigma_rad_s = 0.1 * kDegToRad;
  static constexpr double kPitch_rad = 40.0 * kDegToRad;

  std::vector<Sample> walk(double rest_s, const std::vector<Eigen::Vector3d>& strides,
                           double start_in_swing_s = 0.0) {
    std::vector<Sample> out;
    double t = 0.0;
    const auto emit = [&](const Eigen::Vector3d& acc_nav, const Eigen::Matrix3d& C_nav_body,
                          const Eigen::Vector3d& rate_nav_rad_s) {
      std::normal_distribution<double> n(0.0, 1.0);
      const Eigen::Vector3d f_nav = acc_nav + Eigen::Vector3d(0.0, 0.0, kStandardGravity_m_s2);
      Sample s{t, C_nav_body.transpose() * f_nav,
               C_nav_body.transpose() * rate_nav_rad_s + gyro_bias_rad_s};
      for (int i = 0; i < 3; ++i) {
        s.acc_body_m_s2[i] += acc_sigma_m_s2 * n(rng_);
        s.gyro_body_rad_s[i] += gyro_sigma_rad_s * n(rng_);
      }
      out.push_back(s);
      t += 1.0 / kRate_hz;
    };
    const auto stand = [&](double duration_s) {
      for (int k = 0; k < static_cast<int>(duration_s * kRate_hz); ++k) {
        emit(Eigen::Vector3d::Zero(), C_nav_body0_, Eigen::Vector3d::Zero());
      }
    };
    stand(rest_s);
    const int swing_samples = static_cast<int>(kSwing_s * kRate_hz);
    for (std::size_t i = 0; i < strides.size(); ++i) {
      // Pitch P sin(2 pi u) sin(pi u), u the swing's phase in [0, 1]: toes down, then heel
      // down, flat and at zero rate at both ends; the rate is largest mid-swing, where the
      // along-track acceleration crosses zero (as on a real foot).
      const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(strides[i]).normalized();
      const int first = i == 0 ? static_cast<int>(start_in_swing_s * kRate_hz) : 0;
      for (int k = first; k < swing_samples; ++k) {
        const double u = static_cast<double>(k) / swing_samples;
        const double phase = 2.0 * kPi * u;
        const double pitch = kPitch_rad * std::sin(phase) * std::sin(kPi * u);
        const double rate = kPitch_rad / kSwing_s *
                            (2.0 * kPi * std::cos(phase) * std::sin(kPi * u) +
                             kPi * std::sin(phase) * std::cos(kPi * u));
        const Eigen::Matrix3d C = Eigen::AngleAxisd(pitch, axis).toRotationMatrix() * C_nav_body0_;
        emit(kPeakAcc_m_s2 * std::sin(phase) * strides[i], C, rate * axis);
      }
      stand(kStance_s);
    }
    return out;
  }

 private:
  std::mt19937 rng_;
  Eigen::Matrix3d C_nav_body0_;
};

DeadReckoningParams footParams() {
  return builtinProfile("foot-mounted").profile.params;
}

DeadReckoningOutput run(ZuptIns& ins, const std::vector<Sample>& samples) {
  DeadReckoningOutput last;
  for (const Sample& s : samples) {
    last = ins.update(s.t_s, s.acc_body_m_s2, s.gyro_body_rad_s);
  }
  return last;
}

TEST(DrZuptIns, OutAndBackClosesAndMeasuresTheStrides) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    WalkGenerator gen(seed);
    const Eigen::Vector3d east(1, 0, 0), north(0, 1, 0);
    std::vector<Eigen::Vector3d> strides;
    for (int i = 0; i < 6; ++i)
      strides.push_back(east);
    for (int i = 0; i < 4; ++i)
      strides.push_back(north);
    for (int i = 0; i < 6; ++i)
      strides.push_back(-east);
    for (int i = 0; i < 4; ++i)
      strides.push_back(-north);
    ZuptIns ins(footParams());
    const DeadReckoningOutput last = run(ins, gen.walk(2.0, strides));
    ASSERT_TRUE(ins.aligned());
    const ZuptInsAlignment& a = ins.state().alignment;
    EXPECT_TRUE(a.still_at_start);
    EXPECT_TRUE(a.gyro_bias_measured);
    EXPECT_NEAR(a.gravity_m_s2, kStandardGravity_m_s2, 0.01);
    // 20 strides of 0.573 m around a rectangle: closed to a few mm, distance to 1 %.
    EXPECT_LT(last.pos_nav_m.head<2>().norm(), 0.02) << "seed " << seed;
    EXPECT_LT(std::abs(last.pos_nav_m.z()), 0.02) << "seed " << seed;
    EXPECT_NEAR(last.distance_m, 20 * kStride_m, 0.01 * 20 * kStride_m) << "seed " << seed;
    // The gyro bias from the rest (ZARU) and its noise-normalised detector.
    EXPECT_LT((ins.state().gyro_bias_rad_s - gen.gyro_bias_rad_s).norm(), 0.1 * kDegToRad);
    EXPECT_GT(ins.state().counters.zaru_samples, 0u);
    EXPECT_EQ(ins.detector().noiseMeasurements(), 1);
    EXPECT_NEAR(ins.detector().sigmaAcc(), gen.acc_sigma_m_s2, 0.1 * gen.acc_sigma_m_s2);
    EXPECT_NEAR(ins.detector().sigmaGyro(), gen.gyro_sigma_rad_s, 0.1 * gen.gyro_sigma_rad_s);
    EXPECT_EQ(ins.state().counters.stances, 20u);
  }
}

TEST(DrZuptIns, StairsKeepTheirHeight) {
  WalkGenerator gen(7);
  // Each stride rises 0.17 m per 0.3 m of run: the vertical channel is free.
  const Eigen::Vector3d step = Eigen::Vector3d(0.3, 0.0, 0.17).normalized();
  const std::vector<Eigen::Vector3d> strides(10, step);
  ZuptIns ins(footParams());
  const DeadReckoningOutput last = run(ins, gen.walk(1.0, strides));
  EXPECT_NEAR(last.pos_nav_m.z(), 10 * kStride_m * step.z(), 0.02);
  EXPECT_NEAR(last.pos_nav_m.head<2>().norm(), 10 * kStride_m * step.head<2>().norm(), 0.02);
}

TEST(DrZuptIns, StartingInMotionAlignsAtTheFirstStance) {
  WalkGenerator gen(3);
  const std::vector<Eigen::Vector3d> strides(8, Eigen::Vector3d(1, 0, 0));
  // No rest: the recording starts in the middle of the first swing.
  const auto samples = gen.walk(0.0, strides, 0.5 * kSwing_s);
  ZuptIns ins(footParams());
  const DeadReckoningOutput last = run(ins, samples);
  ASSERT_TRUE(ins.aligned());
  const ZuptInsAlignment& a = ins.state().alignment;
  EXPECT_FALSE(a.still_at_start);
  // The first stance begins after the half swing (0.3 s); the window lies inside it.
  EXPECT_GT(a.window_start_t_s, 0.5 * kSwing_s - 0.01);
  EXPECT_LT(a.t_s, 0.5 * kSwing_s + kStance_s + 0.01);
  EXPECT_NEAR(a.skipped_s, a.window_start_t_s - samples.front().t_s, 1e-12);
  EXPECT_NEAR(a.gravity_m_s2, kStandardGravity_m_s2, 0.02);
  // From the first stance: the 7 remaining strides.
  EXPECT_NEAR(last.pos_nav_m.head<2>().norm(), 7 * kStride_m, 0.03);
}

TEST(DrZuptIns, NotAlignedWhileMoving) {
  WalkGenerator gen(4);
  gen.acc_sigma_m_s2 = 0.02;
  ZuptIns ins(footParams());
  std::vector<Sample> swing;
  for (int k = 0; k < 2000; ++k) {  // 5 s of a constant 2 rad/s turn: never still
    const double t = k / kRate_hz;
    swing.push_back({t, Eigen::Vector3d(0, 0, kStandardGravity_m_s2), Eigen::Vector3d(0, 0, 2.0)});
  }
  const DeadReckoningOutput last = run(ins, swing);
  EXPECT_FALSE(ins.aligned());
  EXPECT_EQ(last.zupt_rules, kZuptAligning);
  EXPECT_EQ(last.pos_nav_m, Eigen::Vector3d::Zero());
}

TEST(DrZuptIns, BadInputIsCountedAndSkipped) {
  WalkGenerator gen(5);
  ZuptIns ins(footParams());
  const auto samples = gen.walk(1.0, {Eigen::Vector3d(1, 0, 0)});
  run(ins, samples);
  const ZuptInsState before = ins.state();
  const Sample& s = samples.back();
  const auto nan_out =
      ins.update(s.t_s + 0.01, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero());
  EXPECT_EQ(nan_out.status, InputStatus::kNonFinite);
  const auto repeat_out = ins.update(s.t_s, s.acc_body_m_s2, s.gyro_body_rad_s);
  EXPECT_EQ(repeat_out.status, InputStatus::kTimeNotIncreasing);
  EXPECT_EQ(ins.state().counters.rejected_samples, 2u);
  EXPECT_EQ(ins.state().pos_nav_m, before.pos_nav_m);
  EXPECT_EQ(ins.state().counters.samples, before.counters.samples);
  EXPECT_TRUE(ins.state().P.allFinite());
  // Symmetric covariance (kept so after every step).
  EXPECT_LT((ins.state().P - ins.state().P.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace sins::dr
