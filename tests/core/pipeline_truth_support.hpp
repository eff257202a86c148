#pragma once
// Runs the fusion pipeline over a simulated recording and compares its attitude and track with
// the truth in the pipeline's own navigation frame (shared by the pipeline truth tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/calib/mag_calibration.hpp"
#include "core/dr/profile.hpp"
#include "core/pipeline/fusion_pipeline.hpp"
#include "core/sim/simulator.hpp"

namespace sins::pipeline::truth {

struct RunErrors {
  double attitude_rms_deg = 0.0;
  double heading_rms_deg = 0.0;
  double final_track_m = 0.0;
  double max_track_m = 0.0;
  double distance_m = 0.0;
  double t_dr_start_s = -1.0;
  std::uint64_t zupt = 0;
  PipelineCounters counters;
  double finalPercent() const { return 100.0 * final_track_m / distance_m; }
};

/// Runs the pipeline over a recording (magnetometer samples fed in time order before the IMU
/// sample at or after them) and compares with the truth in the pipeline's navigation frame.
inline RunErrors run(const sim::Recording& rec, const PipelineParams& params) {
  FusionPipeline pipeline(params);
  RunErrors e;
  std::size_t next_mag = 0;
  double sum_sq = 0.0, sum_sq_heading = 0.0;
  std::size_t n = 0;
  bool started = false;
  Quat q_nav_world = Quat::Identity();
  Eigen::Vector3d pos0_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d truth_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d diff = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < rec.imu.size(); ++i) {
    while (next_mag < rec.mag.size() && rec.mag[next_mag].t_s <= rec.imu[i].t_s)
      pipeline.processMag(rec.mag[next_mag++]);
    const FusionSample s = pipeline.processImu(rec.imu[i]);
    const sim::TruthSample& truth = rec.truth[i];
    if (!s.ahrs.aligned)
      continue;
    if (!started) {
      started = true;
      e.t_dr_start_s = s.t_s;
      EXPECT_TRUE(s.dr_active);
      // The initial body frame is the body at the end of the (static) alignment.
      if (params.ahrs.frame == ahrs::NavFrame::kInitialBody)
        q_nav_world = truth.q_world_body.conjugate();
      pos0_world = truth.pos_world_m;
    }
    const Quat q_truth = q_nav_world * truth.q_world_body;
    const double err = angleBetween(s.ahrs.q_nav_body, q_truth);
    sum_sq += err * err;
    const EulerZyx et = eulerFromDcm(dcmFromQuat(q_truth));
    double dyaw = s.ahrs.euler.yaw_rad - et.yaw_rad;
    dyaw = std::remainder(dyaw, 2.0 * kPi);
    sum_sq_heading += dyaw * dyaw;
    ++n;
    const Eigen::Vector3d truth_nav = q_nav_world * (truth.pos_world_m - pos0_world);
    e.distance_m += (truth_nav - truth_prev).head<2>().norm();
    truth_prev = truth_nav;
    diff = s.dr.pos_nav_m - truth_nav;
    e.max_track_m = std::max(e.max_track_m, diff.head<2>().norm());
  }
  e.final_track_m = diff.head<2>().norm();
  e.attitude_rms_deg = std::sqrt(sum_sq / std::max<std::size_t>(n, 1)) * kRadToDeg;
  e.heading_rms_deg = std::sqrt(sum_sq_heading / std::max<std::size_t>(n, 1)) * kRadToDeg;
  e.zupt = pipeline.counters().zupt_samples;
  e.counters = pipeline.counters();
  EXPECT_EQ(pipeline.counters().imu_samples, rec.imu.size());
  EXPECT_EQ(pipeline.counters().mag_samples, next_mag);
  EXPECT_EQ(pipeline.counters().imu_rejected, 0u);
  return e;
}

inline PipelineParams params(ahrs::AhrsMode mode, ahrs::NavFrame frame,
                             const std::optional<calib::MagCalibration>& cal) {
  PipelineParams p;
  p.ahrs.mode = mode;
  p.ahrs.frame = frame;
  p.dr = dr::builtinProfile("lab floor").profile.params;  // rules + ZUPT + body-bias baseline
  p.mag_calibration = cal;
  return p;
}

inline void print(const char* what, const RunErrors& e) {
  std::printf(
      "[pipeline] %-34s attitude RMS %.3f deg (heading %.3f), track final %.3f m = %.2f %% of "
      "%.2f m (max %.3f m), DR from %.2f s, ZUPT %llu\n",
      what, e.attitude_rms_deg, e.heading_rms_deg, e.final_track_m, e.finalPercent(), e.distance_m,
      e.max_track_m, e.t_dr_start_s, static_cast<unsigned long long>(e.zupt));
}

}  // namespace sins::pipeline::truth
