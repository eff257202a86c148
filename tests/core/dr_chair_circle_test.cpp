// Dead reckoning on the simulator's chair-circle (the article's swivel chair pushed round a 2 m
// circle: 12 chords of push -> glide -> stop -> turn in place -> pause, 90 s, 12.4 m) and on a
// static run, with the TRUTH attitude converted to the seed's navigation frame (the initial body
// frame): C_nav_body = C_world_body0^T C_world_body. Prints the study table of the issue's
// closing note and asserts its bars.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/dr/dead_reckoning.hpp"
#include "core/dr/profile.hpp"
#include "core/sim/simulator.hpp"

namespace sins::dr {
namespace {

struct TrackError {
  double final_m = 0.0;
  double max_m = 0.0;
  double distance_m = 0.0;  ///< truth path length
  double zupt_fraction = 0.0;
  double finalPercent() const { return 100.0 * final_m / distance_m; }
  double maxPercent() const { return 100.0 * max_m / distance_m; }
};

/// Optional attitude error growing at a constant rate (rotation vector, rad/s, in the nav frame)
/// applied to the truth attitude, as a drifting AHRS would.
/// earth_frame: navigate in the world ENU frame itself (Earth-referenced AHRS, a_n0 = (0,0,g)).
TrackError runOnTruth(const sim::Recording& rec, const DeadReckoningParams& params,
                      const Eigen::Vector3d& attitude_drift_rad_s = Eigen::Vector3d::Zero(),
                      bool earth_frame = false) {
  DeadReckoning dr(params);
  const Eigen::Matrix3d C_body0_world =
      earth_frame ? Eigen::Matrix3d::Identity()
                  : Eigen::Matrix3d(dcmFromQuat(rec.truth.front().q_world_body).transpose());
  const Eigen::Vector3d pos0_world = rec.truth.front().pos_world_m;
  TrackError e;
  Eigen::Vector3d truth_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d diff = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < rec.imu.size(); ++i) {
    const auto& truth = rec.truth[i];
    const Eigen::Matrix3d C_error =
        dcmFromQuat(quatFromRotationVector(attitude_drift_rad_s * rec.imu[i].t_s));
    const Eigen::Matrix3d C_nav_body = C_error * C_body0_world * dcmFromQuat(truth.q_world_body);
    const auto out =
        dr.update(rec.imu[i].t_s, C_nav_body, rec.imu[i].acc_body_m_s2, rec.imu[i].gyro_body_rad_s);
    const Eigen::Vector3d truth_nav = C_body0_world * (truth.pos_world_m - pos0_world);
    e.distance_m += (truth_nav - truth_prev).head<2>().norm();
    truth_prev = truth_nav;
    diff = out.pos_nav_m - truth_nav;
    e.max_m = std::max(e.max_m, diff.head<2>().norm());
  }
  e.final_m = diff.head<2>().norm();
  e.zupt_fraction = static_cast<double>(dr.state().zupt_samples) / rec.imu.size();
  return e;
}

sim::Recording chairCircle(bool noisy, std::uint64_t seed) {
  const auto scenario = sim::scenarioDefaults("chair-circle");
  auto device = noisy ? sim::DeviceConfig{} : sim::DeviceConfig::ideal();
  device.burst32 = true;  // 32-bit words: quantisation far below the noise
  auto rec = sim::simulate(scenario, device, seed);
  EXPECT_TRUE(rec.ok) << rec.error;
  return rec;
}

void print(const std::string& name, const TrackError& e) {
  std::printf("  %-46s final %8.4f m %7.2f %%   max %8.4f m %7.2f %%   ZUPT %4.1f %%\n",
              name.c_str(), e.final_m, e.finalPercent(), e.max_m, e.maxPercent(),
              100.0 * e.zupt_fraction);
}

DeadReckoningParams labFloor() {
  return builtinProfile("lab floor").profile.params;
}

TEST(DrChairCircle, NoiselessTrackWithin1cmOfTruth) {
  const auto rec = chairCircle(false, 1);
  auto pure = labFloor();
  pure.zupt_mode = ZuptMode::kOff;
  pure.baseline_cancellation = false;
  const auto e_pure = runOnTruth(rec, pure);
  // Without noise the "unchanged" band can be tight (less ZUPT latency at each push start).
  auto rules = labFloor();
  rules.acc_unchanged_threshold_m_s2 = 0.005;
  rules.acc_unchanged_smoothing_s = 0.0;
  const auto e_rules = runOnTruth(rec, rules);
  std::printf("chair-circle, noiseless sensors, truth attitude (%.2f m travelled):\n",
              e_pure.distance_m);
  print("integration only", e_pure);
  print("rules (band 0.005 m/s^2, raw a_n) + baseline", e_rules);
  auto zoh = pure;
  zoh.integration = Integration::kZeroOrderHold;
  const auto e_zoh = runOnTruth(rec, zoh);
  print("integration only, zeroth-order hold", e_zoh);
  auto earth = rules;
  earth.initial_specific_force = InitialSpecificForce::kEarthEnu;
  const auto e_earth = runOnTruth(rec, earth, Eigen::Vector3d::Zero(), true);
  print("Earth frame (ENU, a_n0 = g), rules + baseline", e_earth);
  EXPECT_NEAR(e_pure.distance_m, 12.42, 0.01);  // 12 chords of 2 * 2 m * sin(15 deg)
  EXPECT_LT(e_pure.max_m, 0.01);
  EXPECT_LT(e_rules.max_m, 0.01);
  EXPECT_LT(e_earth.max_m, 0.01);
  EXPECT_GT(e_zoh.max_m, 10.0 * e_pure.max_m);  // the article's Fig. 7 point
}

struct Variant {
  std::string name;
  DeadReckoningParams params;
};

std::vector<Variant> studyVariants() {
  std::vector<Variant> v;
  auto p = labFloor();
  p.zupt_mode = ZuptMode::kOff;
  p.baseline_cancellation = false;
  v.push_back({"no ZUPT", p});
  p = labFloor();
  p.baseline_cancellation = false;
  v.push_back({"ZUPT rules", p});
  p = labFloor();
  p.baseline_model = BaselineModel::kNavOffset;
  v.push_back({"ZUPT rules + baseline (article, nav offset)", p});
  p = labFloor();
  p.baseline_model = BaselineModel::kBodyBias;
  v.push_back({"ZUPT rules + baseline (body bias)", p});
  // Each detector (with the body-bias baseline) at its best setting of a small grid
  // (W in {20, 100, 200} samples, gamma in {1.5 .. 30}).
  const auto detector = [&](const char* name, DetectorType type, int window, double gamma) {
    auto d = labFloor();
    d.baseline_model = BaselineModel::kBodyBias;
    d.zupt_mode = ZuptMode::kDetector;
    d.detector.type = type;
    d.detector.window_samples = window;
    d.detector.threshold = gamma;
    d.detector.sigma_acc_m_s2 = 0.014;
    d.detector.sigma_gyro_rad_s = 0.00567 * kDegToRad * std::sqrt(200.0);
    v.push_back({name, d});
  };
  detector("detector MV (W 200, gamma 3)", DetectorType::kAccMovingVariance, 200, 3.0);
  detector("detector MAG (W 100, gamma 1.5)", DetectorType::kAccMagnitude, 100, 1.5);
  detector("detector ARE (W 20, gamma 30)", DetectorType::kAngularRateEnergy, 20, 30.0);
  detector("detector SHOE (W 100, gamma 30)", DetectorType::kGlrtShoe, 100, 30.0);
  return v;
}

TEST(DrChairCircle, AdisNoiseAndBiasStudy) {
  const auto variants = studyVariants();
  std::vector<std::vector<TrackError>> errors(variants.size());
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto rec = chairCircle(true, seed);
    std::printf("chair-circle, ADIS16470 noise + bias (seed %d), truth attitude:\n",
                static_cast<int>(seed));
    for (std::size_t k = 0; k < variants.size(); ++k) {
      errors[k].push_back(runOnTruth(rec, variants[k].params));
      print(variants[k].name, errors[k].back());
    }
  }
  for (std::size_t s = 0; s < 4; ++s) {
    EXPECT_GT(errors[0][s].finalPercent(), 100.0);  // no ZUPT: the bias integrates twice
    EXPECT_GT(errors[1][s].maxPercent(), 10.0);     // rules alone: the bias between stops
    EXPECT_LT(errors[2][s].finalPercent(), 5.0);    // the first bar (article method)
    EXPECT_LT(errors[3][s].finalPercent(), 1.0);    // the goal
    EXPECT_LT(errors[3][s].maxPercent(), 1.0);
  }
}

TEST(DrChairCircle, AttitudeDriftSensitivity) {
  // A drifting tilt error tips gravity into a_n (0.01 deg/s -> 0.9 deg and 0.15 m/s^2 after
  // 90 s); the baseline's nav offset follows it between stops. A heading drift rotates the track
  // about the start, so its error grows with the distance from the start.
  const auto rec = chairCircle(true, 1);
  auto p = labFloor();
  p.baseline_model = BaselineModel::kBodyBias;
  std::printf("chair-circle, seed 1, lab floor + body-bias baseline, drifting attitude error:\n");
  const double r = kDegToRad;
  const struct {
    const char* name;
    Eigen::Vector3d drift_rad_s;
    double max_percent;
  } cases[] = {
      {"none", Eigen::Vector3d::Zero(), 1.0},
      {"roll drift 0.001 deg/s", Eigen::Vector3d(0.001 * r, 0, 0), 1.0},
      {"roll drift 0.01 deg/s", Eigen::Vector3d(0.01 * r, 0, 0), 5.0},
      {"yaw drift 0.01 deg/s", Eigen::Vector3d(0, 0, 0.01 * r), 2.0},
      {"yaw drift 0.1 deg/s", Eigen::Vector3d(0, 0, 0.1 * r), 5.0},
  };
  for (const auto& c : cases) {
    const auto e = runOnTruth(rec, p, c.drift_rad_s);
    print(c.name, e);
    EXPECT_LT(e.maxPercent(), c.max_percent) << c.name;
  }
}

TEST(DrStatic, SixtySecondsWithBiasDriftUnder5cm) {
  auto scenario = sim::scenarioDefaults("static");
  scenario.duration_s = 60.0;
  auto device = sim::DeviceConfig{};
  device.burst32 = true;
  const auto rec = sim::simulate(scenario, device, 11);
  ASSERT_TRUE(rec.ok) << rec.error;
  auto no_zupt = labFloor();
  no_zupt.zupt_mode = ZuptMode::kOff;
  no_zupt.baseline_cancellation = false;
  const auto free = runOnTruth(rec, no_zupt);
  const auto rules = runOnTruth(rec, labFloor());
  std::printf("static 60 s, ADIS16470 noise + bias: drift no ZUPT %.3f m, lab floor %.4f m\n",
              free.max_m, rules.max_m);
  EXPECT_GT(free.max_m, 0.05);
  EXPECT_LT(rules.max_m, 0.05);
}

}  // namespace
}  // namespace sins::dr
