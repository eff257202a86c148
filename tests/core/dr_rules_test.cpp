// Unit tests of each dead-reckoning rule on synthetic navigation-frame acceleration profiles
// (identity attitude, so C_b^n a_b = a_b). Known answers are hand-computed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "core/dr/dead_reckoning.hpp"

namespace sins::dr {
namespace {

constexpr double kRate_Hz = 200.0;
constexpr double kDt = 1.0 / kRate_Hz;
const Eigen::Vector3d kGravitySf(0.0, 0.0, kStandardGravity_m_s2);  // specific force at rest

/// Params with every rule off, a_n0 given: pure integration.
DeadReckoningParams bareParams() {
  DeadReckoningParams p;
  p.initial_specific_force = InitialSpecificForce::kEarthEnu;
  p.zupt_mode = ZuptMode::kOff;
  p.acc_limit_mode = AccLimitMode::kOff;
  p.baseline_cancellation = false;
  p.constrain_vertical = false;
  return p;
}

/// Feeds acc_nav(t) (true acceleration, m/s^2) for duration_s; returns the outputs.
std::vector<DeadReckoningOutput> run(DeadReckoning& dr, double t0, double duration_s,
                                     const std::function<Eigen::Vector3d(double)>& acc_nav) {
  std::vector<DeadReckoningOutput> outs;
  const int n = static_cast<int>(std::lround(duration_s * kRate_Hz));
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * kDt;
    outs.push_back(dr.update(t, Eigen::Matrix3d::Identity(), kGravitySf + acc_nav(t)));
  }
  return outs;
}

Eigen::Vector3d ax(double a) {
  return {a, 0.0, 0.0};
}

TEST(DrIntegration, TrapezoidalIsExactForALinearRamp) {
  // a = k t: v = k t^2 / 2 and p = k t^3 / 6; the trapezoid is exact for v, and for p its error
  // is k t dt^2 / 12 (hand-computed) -- tiny.
  DeadReckoning dr(bareParams());
  const double k = 0.5;
  const auto outs = run(dr, 0.0, 2.0 + kDt / 2, [&](double t) { return ax(k * t); });
  const double t = outs.back().t_s;
  EXPECT_NEAR(outs.back().vel_nav_m_s.x(), k * t * t / 2, 1e-12);
  EXPECT_NEAR(outs.back().pos_nav_m.x(), k * t * t * t / 6, k * t * kDt * kDt / 12 + 1e-12);
}

TEST(DrIntegration, ZeroOrderHoldLagsByHalfAStep) {
  // Constant a from t = 0: ZOH v_i = a (i) dt ... the same as the exact v for a step starting at
  // the first sample, but for the ramp it lags: v_i = k dt^2 i(i-1)/2 = exact - k t dt / 2.
  auto p = bareParams();
  p.integration = Integration::kZeroOrderHold;
  DeadReckoning dr(p);
  const double k = 0.5;
  const auto outs = run(dr, 0.0, 2.0 + kDt / 2, [&](double t) { return ax(k * t); });
  const double t = outs.back().t_s;
  EXPECT_NEAR(outs.back().vel_nav_m_s.x(), k * t * t / 2 - k * t * kDt / 2, 1e-12);
}

TEST(DrEq14, InitialSpecificForceIsEstimatedOverTheStaticPeriod) {
  // Tilted, biased sensor at rest: C_b^n a_b - a_n0 must vanish once a_n0 is averaged.
  auto p = bareParams();
  p.initial_specific_force = InitialSpecificForce::kEstimateAtStart;
  p.alignment_duration_s = 1.0;
  DeadReckoning dr(p);
  const Eigen::Matrix3d C = dcmFromEuler({0.05, -0.03, 1.0});
  const Eigen::Vector3d bias(0.02, -0.01, 0.03);
  const Eigen::Vector3d acc_body = C.transpose() * kGravitySf + bias;
  DeadReckoningOutput out;
  int aligning = 0;
  for (int i = 0; i < 400; ++i) {
    out = dr.update(i * kDt, C, acc_body);
    aligning += (out.zupt_rules & kZuptAligning) ? 1 : 0;
  }
  EXPECT_EQ(aligning, 201);  // samples 0..200 cover the first 1.0 s
  EXPECT_TRUE(dr.state().aligned);
  EXPECT_LT(dr.state().acc_nav0_m_s2.dot(kGravitySf.normalized()), kStandardGravity_m_s2 + 0.05);
  EXPECT_LT(out.acc_nav_raw_m_s2.norm(), 1e-12);
  EXPECT_LT(out.pos_nav_m.norm(), 1e-12);
}

TEST(DrEq14, ExternalWaitsAndEarthFramesSubtractGravity) {
  auto p = bareParams();
  p.initial_specific_force = InitialSpecificForce::kExternal;
  DeadReckoning dr(p);
  auto out = dr.update(0.0, Eigen::Matrix3d::Identity(), kGravitySf + ax(1.0));
  EXPECT_TRUE(out.zupt_rules & kZuptAligning);
  EXPECT_FALSE(dr.state().aligned);
  dr.setInitialSpecificForce(kGravitySf);
  out = dr.update(kDt, Eigen::Matrix3d::Identity(), kGravitySf + ax(1.0));
  EXPECT_NEAR(out.acc_nav_raw_m_s2.x(), 1.0, 1e-12);

  p.initial_specific_force = InitialSpecificForce::kEarthNed;
  DeadReckoning ned(p);
  // NED: gravity points down = +z, so a level body at rest reads specific force (0, 0, -g).
  out = ned.update(0.0, Eigen::Matrix3d::Identity(), -kGravitySf);
  EXPECT_LT(out.acc_nav_raw_m_s2.norm(), 1e-12);
}

TEST(DrKinematics, VerticalConstraintForcesZToZero) {
  auto p = bareParams();
  p.constrain_vertical = true;
  DeadReckoning on(p);
  const auto outs = run(on, 0.0, 1.0, [](double) { return Eigen::Vector3d(0.2, 0.0, 0.5); });
  EXPECT_EQ(outs.back().pos_nav_m.z(), 0.0);
  EXPECT_EQ(outs.back().vel_nav_m_s.z(), 0.0);
  EXPECT_GT(outs.back().pos_nav_m.x(), 0.09);
  p.constrain_vertical = false;
  DeadReckoning off(p);
  const auto free = run(off, 0.0, 1.0, [](double) { return Eigen::Vector3d(0.2, 0.0, 0.5); });
  EXPECT_GT(free.back().pos_nav_m.z(), 0.2);
}

TEST(DrKinematics, AccelerationLimitClipsOrRejects) {
  // 2 m/s^2 for 100 steps of 5 ms: off -> v = 1.0 m/s, clip -> half of it, reject -> nothing.
  auto p = bareParams();
  const auto final_speed = [&](AccLimitMode mode) {
    p.acc_limit_mode = mode;
    p.max_acc_m_s2 = 1.0;
    DeadReckoning dr(p);
    const auto outs = run(dr, 0.0, 101 * kDt, [](double) { return ax(2.0); });
    EXPECT_EQ(outs.size(), 101u);
    EXPECT_EQ(dr.state().limited_samples, mode == AccLimitMode::kOff ? 0u : outs.size());
    return outs.back().vel_nav_m_s.x();
  };
  EXPECT_NEAR(final_speed(AccLimitMode::kOff), 2.0 * 0.5, 1e-9);
  EXPECT_NEAR(final_speed(AccLimitMode::kClip), 1.0 * 0.5, 1e-9);
  EXPECT_NEAR(final_speed(AccLimitMode::kReject), 0.0, 1e-12);
}

/// Rules on, only the acceleration rule (the velocity rule disabled).
DeadReckoningParams accRuleParams() {
  auto p = bareParams();
  p.zupt_mode = ZuptMode::kKinematicRules;
  p.acc_unchanged_duration_s = 0.5;
  p.acc_unchanged_threshold_m_s2 = 0.05;
  p.acc_unchanged_smoothing_s = 0.0;  // the article's rule on raw a_n
  p.vel_unchanged_duration_s = 0.0;
  return p;
}

TEST(DrZuptRules, ConstantAccelerationFor600msFiresThe500msRule) {
  DeadReckoning dr(accRuleParams());
  const auto outs = run(dr, 0.0, 0.6, [](double) { return ax(0.3); });
  // First ZUPT sample: unchanged run longer than 0.5 s, i.e. sample 101 (t = 0.505 s).
  int first = -1;
  for (std::size_t i = 0; i < outs.size(); ++i) {
    if (outs[i].zupt) {
      first = static_cast<int>(i);
      break;
    }
  }
  EXPECT_EQ(first, 101);
  EXPECT_EQ(outs[101].zupt_rules, kZuptAccelerationUnchanged);
  EXPECT_EQ(outs.back().vel_nav_m_s.norm(), 0.0);
}

TEST(DrZuptRules, ConstantAccelerationFor400msDoesNotFire) {
  // +0.3 m/s^2 for 400 ms then -0.3 for 400 ms: never unchanged for 500 ms, so no ZUPT, and the
  // chair ends at rest having moved 0.3*0.4^2 = 0.048 m.
  DeadReckoning dr(accRuleParams());
  const auto outs = run(dr, 0.0, 0.8, [](double t) { return ax(t < 0.4 - 1e-9 ? 0.3 : -0.3); });
  for (const auto& o : outs) {
    ASSERT_FALSE(o.zupt) << "t = " << o.t_s;
  }
  EXPECT_NEAR(outs.back().pos_nav_m.x(), 0.048, 2e-3);
}

TEST(DrZuptRules, ThresholdDefinesUnchanged) {
  // A 0.1 m/s^2 square wave with a 0.2 s period: within a 0.3 band it is "unchanged" (fires), a
  // 0.05 band sees every edge (never fires).
  const auto wave = [](double t) { return ax(std::fmod(t, 0.2) < 0.1 ? 0.1 : 0.0); };
  auto p = accRuleParams();
  p.acc_unchanged_threshold_m_s2 = 0.3;
  DeadReckoning wide(p);
  EXPECT_TRUE(run(wide, 0.0, 1.0, wave).back().zupt);
  p.acc_unchanged_threshold_m_s2 = 0.05;
  DeadReckoning narrow(p);
  for (const auto& o : run(narrow, 0.0, 1.0, wave)) {
    ASSERT_FALSE(o.zupt);
  }
}

TEST(DrZuptRules, SmoothingKeepsTheRuleWorkingInSensorNoise) {
  // ADIS16470-like white noise (0.014 m/s^2 per axis and sample at 200 Hz) at rest for 3 s: on raw
  // a_n a 0.02 m/s^2 band breaks every few samples (never 500 ms unchanged), the 50 ms low-pass
  // brings the noise to ~0.003 m/s^2 and the rule holds v = 0 after ~0.5 s.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.014);
  std::vector<Eigen::Vector3d> samples(600);
  for (auto& n : samples) {
    n = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  const auto zupt_fraction = [&](double smoothing_s) {
    auto p = accRuleParams();
    p.acc_unchanged_threshold_m_s2 = 0.02;
    p.acc_unchanged_smoothing_s = smoothing_s;
    DeadReckoning dr(p);
    int i = 0;
    int zupts = 0;
    for (const auto& o : run(dr, 0.0, 3.0, [&](double) { return samples[i++]; })) {
      zupts += o.zupt ? 1 : 0;
    }
    return zupts / 600.0;
  };
  EXPECT_EQ(zupt_fraction(0.0), 0.0);
  EXPECT_GT(zupt_fraction(0.05), 0.75);
}

TEST(DrZuptRules, RunMeanReferenceToleratesTwiceTheDrift) {
  // a drifts at 0.05 m/s^2 per s: against the run start a 0.02 band lasts 0.4 s (< 500 ms, no
  // ZUPT); against the run mean (which follows at half the slope) it lasts 0.8 s (ZUPT).
  const auto fired = [](UnchangedReference reference) {
    auto p = accRuleParams();
    p.acc_unchanged_threshold_m_s2 = 0.02;
    p.unchanged_reference = reference;
    DeadReckoning dr(p);
    bool any = false;
    for (const auto& o : run(dr, 0.0, 3.0, [](double t) { return ax(0.05 * t); })) {
      any = any || o.zupt;
    }
    return any;
  };
  EXPECT_FALSE(fired(UnchangedReference::kRunStart));
  EXPECT_TRUE(fired(UnchangedReference::kRunMean));
}

DeadReckoningParams velRuleParams(double duration_s) {
  auto p = bareParams();
  p.zupt_mode = ZuptMode::kKinematicRules;
  p.acc_unchanged_duration_s = 0.0;
  p.vel_unchanged_duration_s = duration_s;
  p.vel_unchanged_threshold_m_s = 0.01;
  return p;
}

TEST(DrZuptRules, VelocityUnchangedFor2sFiresThe2sRule) {
  // Accelerate 0.5 m/s^2 for 1 s (v changes), then glide at 0.5 m/s: fires 2 s into the glide.
  DeadReckoning dr(velRuleParams(2.0));
  const auto outs = run(dr, 0.0, 3.5, [](double t) { return ax(t < 1.0 - 1e-9 ? 0.5 : 0.0); });
  double first_t = -1.0;
  for (const auto& o : outs) {
    if (o.zupt) {
      first_t = o.t_s;
      EXPECT_EQ(o.zupt_rules, kZuptVelocityUnchanged);
      break;
    }
  }
  // The run starts when v enters the 0.01 m/s band of its final value (t ~ 0.98 s).
  EXPECT_NEAR(first_t, 1.0 + 2.0, 0.05);
  EXPECT_EQ(outs.back().vel_nav_m_s.norm(), 0.0);
}

TEST(DrZuptRules, VelocityUnchangedFor1500msDoesNotFire) {
  DeadReckoning dr(velRuleParams(2.0));
  // 0.5 s accelerating, 1.5 s gliding, 0.5 s accelerating again.
  const auto outs = run(dr, 0.0, 2.5, [](double t) { return ax(t < 0.5 || t >= 2.0 ? 0.5 : 0.0); });
  for (const auto& o : outs) {
    ASSERT_FALSE(o.zupt) << "t = " << o.t_s;
  }
  EXPECT_NEAR(outs.back().vel_nav_m_s.x(), 0.5, 0.01);
}

TEST(DrZuptRules, OffModeNeverResets) {
  DeadReckoning dr(bareParams());
  const auto outs = run(dr, 0.0, 5.0, [](double) { return ax(0.01); });
  EXPECT_NEAR(outs.back().vel_nav_m_s.x(), 0.01 * outs.back().t_s, 1e-9);
}

TEST(DrBaseline, BaselineConvergesDuringZuptAndIsSubtracted) {
  // A constant (0.02, -0.01) m/s^2 offset appears after alignment (bias drift). While the chair
  // rests the rules hold v = 0 and the baseline converges to the offset. A push a = A sin(2 pi t/T)
  // (A = 0.5 m/s^2, T = 2 s, never "unchanged" for 500 ms) then moves the chair A T^2 / (2 pi)
  // = 0.3183 m; without cancellation the offset adds 0.5 * 0.02 * T^2 = 0.04 m.
  const Eigen::Vector3d offset(0.02, -0.01, 0.0);
  constexpr double kA = 0.5, kT = 2.0, kPush = 10.0;
  const auto profile = [&](double t) {
    const double a = t < kPush || t > kPush + kT ? 0.0 : kA * std::sin(2 * kPi * (t - kPush) / kT);
    return Eigen::Vector3d(ax(a) + offset);
  };
  auto p = bareParams();
  p.zupt_mode = ZuptMode::kKinematicRules;
  p.acc_unchanged_threshold_m_s2 = 0.05;
  p.acc_unchanged_smoothing_s = 0.0;
  // Against the run's mean: the run that began before the baseline converged follows it down.
  p.unchanged_reference = UnchangedReference::kRunMean;
  p.constrain_vertical = true;
  p.baseline_cancellation = true;
  p.baseline_forgetting_per_s = 0.3;
  const double expected = kA * kT * kT / (2 * kPi);
  DeadReckoning with(p);
  const auto outs = run(with, 0.0, kPush + kT, profile);
  const auto before_push_index = static_cast<std::size_t>(9.9 * kRate_Hz);
  const auto& before_push = outs[before_push_index];
  EXPECT_NEAR(before_push.baseline_nav_m_s2.x(), 0.02, 1e-4);
  EXPECT_NEAR(before_push.baseline_nav_m_s2.y(), -0.01, 1e-4);
  EXPECT_NEAR(before_push.acc_nav_corrected_m_s2.x(), 0.0, 1e-4);
  // The rule needs |a| to leave the 0.05 m/s^2 band first (32 ms into the push): a short ZUPT
  // latency that costs ~1.6 mm here.
  for (std::size_t i = static_cast<std::size_t>((kPush + 0.04) * kRate_Hz); i < outs.size(); ++i) {
    ASSERT_FALSE(outs[i].zupt) << "t = " << outs[i].t_s;
  }
  // Displacement over the push (the first 0.5 s, before any ZUPT, drifted by the offset).
  const Eigen::Vector3d push = outs.back().pos_nav_m - before_push.pos_nav_m;
  EXPECT_NEAR(push.x(), expected, 2e-3);
  EXPECT_NEAR(push.y(), 0.0, 1e-6);

  p.baseline_cancellation = false;
  DeadReckoning without(p);
  const auto raw = run(without, 0.0, kPush + kT, profile);
  const Eigen::Vector3d raw_push = raw.back().pos_nav_m - raw[before_push_index].pos_nav_m;
  // (the offset integrates from the end of the ZUPT latency, 32 ms into the push)
  EXPECT_NEAR(raw_push.x(), expected + 0.04, 4e-3);
  EXPECT_NEAR(raw_push.y(), -0.5 * 0.01 * (kT - 0.032) * (kT - 0.032), 1e-4);
}

TEST(DrOutputs, DistanceIsThePathLength) {
  // a = A cos(w t) over one period: v = A/w sin(w t), p = A/w^2 (1 - cos(w t)) goes out to
  // 2A/w^2 and back, so p ends at 0 and the distance is 4A/w^2.
  constexpr double kA = 0.5, kW = kPi / 2;
  DeadReckoning dr(bareParams());
  const auto outs = run(dr, 0.0, 4.0 + kDt, [&](double t) { return ax(kA * std::cos(kW * t)); });
  EXPECT_NEAR(outs.back().pos_nav_m.x(), 0.0, 1e-4);
  EXPECT_NEAR(outs.back().distance_m, 4 * kA / (kW * kW), 1e-4);
}

TEST(DrInput, BadSamplesAreRejectedAndCounted) {
  DeadReckoning dr(bareParams());
  run(dr, 0.0, 1.0, [](double) { return ax(0.1); });
  const auto before = dr.state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_EQ(dr.update(nan, I, kGravitySf).status, InputStatus::kNonFinite);
  EXPECT_EQ(dr.update(2.0, I, Eigen::Vector3d(nan, 0, 0)).status, InputStatus::kNonFinite);
  EXPECT_EQ(dr.update(2.0, 2.0 * I, kGravitySf).status, InputStatus::kNotRotation);
  EXPECT_EQ(dr.update(2.0, -I, kGravitySf).status, InputStatus::kNotRotation);  // det = -1
  EXPECT_EQ(dr.update(0.5, I, kGravitySf).status, InputStatus::kTimeNotIncreasing);
  EXPECT_EQ(dr.state().rejected_samples, 5u);
  EXPECT_EQ(dr.state().pos_nav_m, before.pos_nav_m);
  EXPECT_EQ(dr.state().vel_nav_m_s, before.vel_nav_m_s);
  EXPECT_STRNE(inputStatusText(InputStatus::kNotRotation), "unknown");
}

TEST(DrInput, GapsAreNotIntegrated) {
  DeadReckoning dr(bareParams());
  run(dr, 0.0, 1.0, [](double) { return ax(0.1); });
  const double v = dr.state().vel_nav_m_s.x();
  const auto out = dr.update(5.0, Eigen::Matrix3d::Identity(), kGravitySf + ax(0.1));
  EXPECT_TRUE(out.gap);
  EXPECT_EQ(dr.state().gaps, 1u);
  EXPECT_EQ(dr.state().vel_nav_m_s.x(), v);
}

TEST(DrReset, ResetStartsOver) {
  auto p = bareParams();
  p.initial_specific_force = InitialSpecificForce::kEstimateAtStart;
  DeadReckoning dr(p);
  run(dr, 0.0, 3.0, [](double t) { return ax(t > 1.5 ? 0.2 : 0.0); });
  EXPECT_GT(dr.state().pos_nav_m.norm(), 0.0);
  dr.reset();
  EXPECT_FALSE(dr.state().aligned);
  EXPECT_EQ(dr.state().pos_nav_m.norm(), 0.0);
  EXPECT_EQ(dr.state().distance_m, 0.0);
  EXPECT_EQ(dr.state().samples, 0u);
}

}  // namespace
}  // namespace sins::dr
