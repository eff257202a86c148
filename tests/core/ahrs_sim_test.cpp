// AHRS against the simulator's ground truth: static, calibration-tumble, chair-circle, figure-eight
// and a magnet near the sensor, for both modes. Magnetometer samples are calibrated (no hard/soft
// iron) but keep the RM3100 noise; the IMU keeps every ADIS16470 error (noise, turn-on and in-run
// bias, scale and cross-axis errors).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/ahrs/ahrs.hpp"
#include "core/sim/simulator.hpp"
#include "tests/core/ahrs_synthetic.hpp"

namespace sins::ahrs {
namespace {

using test::AttitudeErrors;

sim::DeviceConfig calibratedMagDevice(bool calibrated_acc = false) {
  sim::DeviceConfig d;  // realistic IMU errors
  if (calibrated_acc) {
    // An accelerometer bias b is indistinguishable from a tilt of b/g (3 mg = 0.17 deg) for any
    // AHRS in an Earth frame: the static accuracy test assumes the accelerometer calibration of
    // issue 4 has removed it (gyro errors all stay).
    d.accel.turn_on_bias_mg = 0.0;
    d.accel.scale_error_ppm = 0.0;
    d.accel.cross_axis_deg = 0.0;
  }
  d.mag.hard_iron_uT.setZero();
  d.mag.soft_iron.setIdentity();
  d.mag.misalignment_deg.setZero();
  return d;
}

struct SimRun {
  std::vector<AhrsOutput> out;
  std::vector<Quat> truth_nav_body;
  AhrsCounters counters;
};

/// Runs a recording; truth is expressed in the AHRS's navigation frame (ENU directly, or the
/// initial body frame: q_truth_rel = q_world_body0^-1 * q_world_body).
SimRun runOnRecording(const sim::Recording& rec, const AhrsParams& p) {
  Ahrs ahrs(p);
  SimRun run;
  run.out = test::runAhrs(ahrs, rec.imu, rec.mag);
  run.counters = ahrs.counters();
  const Quat q0 = rec.truth.front().q_world_body;
  for (const auto& t : rec.truth)
    run.truth_nav_body.push_back(p.frame == NavFrame::kInitialBody ? q0.conjugate() * t.q_world_body
                                                                   : t.q_world_body);
  return run;
}

AttitudeErrors errorsOf(const SimRun& run, const AhrsParams& p, const sim::Recording& rec,
                        double t_from) {
  Eigen::Vector3d up(0, 0, 1);
  if (p.frame == NavFrame::kInitialBody)
    up = rec.truth.front().q_world_body.conjugate() * up;
  return test::attitudeErrors(run.out, run.truth_nav_body, t_from, up);
}

void print(const char* what, const AhrsParams& p, const AttitudeErrors& e) {
  std::printf(
      "[ahrs] %-28s %-4s %-7s rms total %.3f deg, incl %.3f (max %.3f), heading %.3f (max %.3f)\n",
      what, toString(p.mode), toString(p.frame), e.rms_total_deg, e.rms_inclination_deg,
      e.max_inclination_deg, e.rms_heading_deg, e.max_heading_deg);
}

AhrsParams paramsFor(AhrsMode mode, NavFrame frame) {
  AhrsParams p;
  p.mode = mode;
  p.frame = frame;
  return p;
}

sim::Recording record(const std::string& scenario, double duration_s,
                      std::vector<sim::DisturbanceEpisode> disturbances = {},
                      bool calibrated_acc = false) {
  sim::ScenarioConfig sc = sim::scenarioDefaults(scenario);
  sc.duration_s = duration_s;
  sc.disturbances = std::move(disturbances);
  return sim::simulate(sc, calibratedMagDevice(calibrated_acc), 2026);
}

class AhrsSimModes : public ::testing::TestWithParam<std::tuple<AhrsMode, NavFrame>> {};

TEST_P(AhrsSimModes, Static60s) {
  const auto [mode, frame] = GetParam();
  const AhrsParams p = paramsFor(mode, frame);
  {
    // Raw accelerometer (turn-on bias): reported only, the bias shows as a constant tilt.
    const sim::Recording rec = record("static", 60.0);
    ASSERT_TRUE(rec.ok) << rec.error;
    print("static 60 s, raw acc", p, errorsOf(runOnRecording(rec, p), p, rec, 2.5));
  }
  const sim::Recording rec = record("static", 60.0, {}, true);
  ASSERT_TRUE(rec.ok) << rec.error;
  const SimRun run = runOnRecording(rec, p);
  const AttitudeErrors e = errorsOf(run, p, rec, 2.5);
  print("static 60 s, calibrated acc", p, e);
  ASSERT_GT(e.count, 1000);
  EXPECT_LT(e.rms_inclination_deg, 0.1);
  EXPECT_LT(e.rms_heading_deg, 0.5);
}

TEST_P(AhrsSimModes, ChairCircle) {
  const auto [mode, frame] = GetParam();
  const sim::Recording rec = record("chair-circle", 90.0);
  ASSERT_TRUE(rec.ok) << rec.error;
  const AhrsParams p = paramsFor(mode, frame);
  const SimRun run = runOnRecording(rec, p);
  const AttitudeErrors e = errorsOf(run, p, rec, 2.5);
  print("chair-circle 90 s", p, e);
  ASSERT_GT(e.count, 1000);
  if (mode == AhrsMode::kMekf)
    EXPECT_LT(e.rms_total_deg, 1.5);
  else
    EXPECT_LT(e.rms_total_deg, 5.0);  // reported; the seed is not required to reach 1.5 deg
}

TEST_P(AhrsSimModes, CalibrationTumble) {
  const auto [mode, frame] = GetParam();
  const sim::Recording rec = record("calibration-tumble", 60.0);
  if (!rec.ok)
    GTEST_SKIP() << "simulator: " << rec.error;
  const AhrsParams p = paramsFor(mode, frame);
  const SimRun run = runOnRecording(rec, p);
  const AttitudeErrors e = errorsOf(run, p, rec, 2.5);
  print("calibration-tumble 60 s", p, e);
  ASSERT_GT(e.count, 1000);
  if (mode == AhrsMode::kMekf)
    EXPECT_LT(e.rms_total_deg, 1.5);
  else
    EXPECT_LT(e.rms_total_deg, 5.0);
}

TEST_P(AhrsSimModes, FigureEight) {
  // Free 3-D motion: heading along the path, banking and heave, so the accelerometer carries
  // centripetal and heave accelerations the whole time (a harder case than the chair circle).
  const auto [mode, frame] = GetParam();
  const sim::Recording rec = record("figure-eight", 60.0);
  ASSERT_TRUE(rec.ok) << rec.error;
  const AhrsParams p = paramsFor(mode, frame);
  const SimRun run = runOnRecording(rec, p);
  const AttitudeErrors e = errorsOf(run, p, rec, 2.5);
  print("figure-eight 60 s", p, e);
  std::printf("[ahrs]   figure-eight max total %.3f deg\n", e.max_total_deg);
  ASSERT_GT(e.count, 1000);
  // Thresholds: the measured errors (simulator seed 2026, both frames) with a 1.5x margin.
  // mekf measured rms 1.61-1.67 deg, max 2.47-2.72 deg: mostly inclination (1.5 deg rms), the
  // banking turns' sustained centripetal acceleration that passes the |a| gate and tilts any
  // accelerometer-referenced AHRS (the pipeline's acceleration compensation is not used here).
  // seed measured rms 4.10 deg, max 10.0-10.2 deg (heading follows the tilt errors).
  if (mode == AhrsMode::kMekf) {
    EXPECT_LT(e.rms_total_deg, 2.5);
    EXPECT_LT(e.max_total_deg, 4.0);
  } else {
    EXPECT_LT(e.rms_total_deg, 6.0);
    EXPECT_LT(e.max_total_deg, 15.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, AhrsSimModes,
                         ::testing::Values(std::make_tuple(AhrsMode::kSeed, NavFrame::kInitialBody),
                                           std::make_tuple(AhrsMode::kSeed, NavFrame::kEnu),
                                           std::make_tuple(AhrsMode::kMekf, NavFrame::kEnu),
                                           std::make_tuple(AhrsMode::kMekf,
                                                           NavFrame::kInitialBody)),
                         [](const auto& info) {
                           return std::string(toString(std::get<0>(info.param))) + "_" +
                                  (std::get<1>(info.param) == NavFrame::kInitialBody ? "initial"
                                                                                     : "enu");
                         });

/// A 20 uT magnet carried with the sensor for 10 s during the chair circle, for both modes.
struct MagnetCase {
  AhrsMode mode;
  const char* name;
  Eigen::Vector3d field_body_uT;
  /// mag_innovation_tolerance_rad in degrees (0: the default, off).
  double innovation_tolerance_deg = 0.0;
};

class AhrsSimMagnet : public ::testing::TestWithParam<MagnetCase> {};

TEST_P(AhrsSimMagnet, GatesKeepHeadingWithin3Degrees) {
  const MagnetCase c = GetParam();
  sim::DisturbanceEpisode magnet;
  magnet.start_s = 30.0;
  magnet.duration_s = 10.0;
  magnet.field_uT = c.field_body_uT;
  const sim::Recording rec = record("chair-circle", 50.0, {magnet});
  ASSERT_TRUE(rec.ok) << rec.error;
  AhrsParams p = paramsFor(c.mode, NavFrame::kEnu);
  p.mag_innovation_tolerance_rad = c.innovation_tolerance_deg * kDegToRad;
  const SimRun gated = runOnRecording(rec, p);
  p.gates_enabled = false;
  const SimRun open = runOnRecording(rec, p);
  // The seed's own heading error while pushing (accelerations pass the |a| test) is not the
  // magnet's: for the seed the heading is compared at the stops (truth not moving).
  std::vector<AhrsOutput> gated_out = gated.out, open_out = open.out;
  if (c.mode == AhrsMode::kSeed) {
    for (std::size_t i = 0; i < rec.truth.size(); ++i)
      if (rec.truth[i].moving)
        gated_out[i].aligned = open_out[i].aligned = false;  // excluded from the statistics
  }
  const AttitudeErrors e_gated = test::attitudeErrors(gated_out, gated.truth_nav_body, 29.0);
  const AttitudeErrors e_open = test::attitudeErrors(open_out, open.truth_nav_body, 29.0);
  std::printf("[ahrs] magnet %s (body %.0f,%.0f,%.0f uT), 10 s:\n", c.name, c.field_body_uT.x(),
              c.field_body_uT.y(), c.field_body_uT.z());
  print("  gates on", p, e_gated);
  print("  gates off", p, e_open);
  const AhrsCounters& k = gated.counters;
  std::printf(
      "[ahrs]   gates: mag used %llu, rejected norm %llu, dip %llu, innovation %llu, hold-off "
      "%llu\n",
      static_cast<unsigned long long>(k.mag_used),
      static_cast<unsigned long long>(k.mag_rejected_norm),
      static_cast<unsigned long long>(k.mag_rejected_dip),
      static_cast<unsigned long long>(k.mag_rejected_innovation),
      static_cast<unsigned long long>(k.mag_holdoff));
  EXPECT_LT(e_gated.max_heading_deg, 3.0);
  EXPECT_GT(e_open.max_heading_deg, 3.0);
  EXPECT_GT(k.mag_rejected_norm + k.mag_rejected_dip + k.mag_rejected_innovation, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Magnets, AhrsSimMagnet,
    ::testing::Values(
        // Changes |m| by > 10 uT at every heading: the article's norm test catches it.
        MagnetCase{AhrsMode::kSeed, "norm-changing", Eigen::Vector3d(12.0, 0.0, -16.0)},
        MagnetCase{AhrsMode::kMekf, "norm-changing", Eigen::Vector3d(12.0, 0.0, -16.0)},
        // Horizontal, nearly keeps |m| and dip at some headings: only the gyro can tell, with
        // the heading-innovation test (off by default: on the BROAD recordings it costs 0.24 deg
        // of mean total error, see core/ahrs/README.md).
        MagnetCase{AhrsMode::kMekf, "horizontal", Eigen::Vector3d(0.0, 20.0, 0.0), 5.0}),
    [](const auto& info) {
      return std::string(toString(info.param.mode)) + "_" +
             (info.param.field_body_uT.z() != 0.0 ? "norm_changing" : "horizontal");
    });

}  // namespace
}  // namespace sins::ahrs
