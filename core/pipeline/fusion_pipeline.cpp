#include "core/pipeline/fusion_pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "core/dr/profile.hpp"

namespace sins::pipeline {
namespace {

/// AHRS settings that define the navigation frame or its alignment: changing one needs a new
/// alignment. (Every other AHRS field also needs a new Ahrs, whose state cannot be carried over.)
bool sameAhrsParams(const ahrs::AhrsParams& a, const ahrs::AhrsParams& b) {
  return a.mode == b.mode && a.frame == b.frame && a.declination_rad == b.declination_rad &&
         a.use_magnetometer == b.use_magnetometer &&
         a.alignment_duration_s == b.alignment_duration_s &&
         a.alignment_timeout_s == b.alignment_timeout_s &&
         a.rest_gyro_threshold_rad_s == b.rest_gyro_threshold_rad_s &&
         a.rest_acc_threshold_m_s2 == b.rest_acc_threshold_m_s2 &&
         a.rest_min_duration_s == b.rest_min_duration_s &&
         a.rest_filter_tau_s == b.rest_filter_tau_s && a.gates_enabled == b.gates_enabled &&
         a.acc_norm_tolerance_m_s2 == b.acc_norm_tolerance_m_s2 &&
         a.mag_norm_tolerance_uT == b.mag_norm_tolerance_uT &&
         a.dip_tolerance_rad == b.dip_tolerance_rad &&
         a.mag_innovation_tolerance_rad == b.mag_innovation_tolerance_rad &&
         a.mag_innovation_timeout_s == b.mag_innovation_timeout_s &&
         a.acc_holdoff_s == b.acc_holdoff_s && a.mag_holdoff_s == b.mag_holdoff_s &&
         a.mag_max_age_s == b.mag_max_age_s && a.max_imu_gap_s == b.max_imu_gap_s &&
         a.gn_max_iterations == b.gn_max_iterations && a.gn_tolerance_rad == b.gn_tolerance_rad &&
         a.seed_gyro_noise_floor_rad_s == b.seed_gyro_noise_floor_rad_s &&
         a.seed_acc_noise_floor_m_s2 == b.seed_acc_noise_floor_m_s2 &&
         a.seed_initial_p == b.seed_initial_p &&
         a.gyro_noise_density_rad_s_rthz == b.gyro_noise_density_rad_s_rthz &&
         a.gyro_bias_random_walk_rad_s2_rthz == b.gyro_bias_random_walk_rad_s2_rthz &&
         a.acc_direction_noise_rad_rts == b.acc_direction_noise_rad_rts &&
         a.acc_dynamic_scale_m_s2 == b.acc_dynamic_scale_m_s2 &&
         a.mag_heading_noise_rad_rts == b.mag_heading_noise_rad_rts &&
         a.rest_gyro_noise_density_rad_s_rthz == b.rest_gyro_noise_density_rad_s_rthz &&
         a.rest_bias_gate_sigma == b.rest_bias_gate_sigma &&
         a.mekf_initial_tilt_std_rad == b.mekf_initial_tilt_std_rad &&
         a.mekf_initial_heading_std_rad == b.mekf_initial_heading_std_rad &&
         a.mekf_initial_bias_std_rad_s == b.mekf_initial_bias_std_rad_s &&
         a.mekf_unaligned_bias_std_rad_s == b.mekf_unaligned_bias_std_rad_s;
}

}  // namespace

FusionPipeline::FusionPipeline(const PipelineParams& params)
    : params_(params),
      ahrs_(effectiveAhrsParams(params)),
      dr_(effectiveDrParams(params)),
      ins_(params.dr) {}

ahrs::AhrsParams FusionPipeline::effectiveAhrsParams(const PipelineParams& p) {
  ahrs::AhrsParams a = p.ahrs;
  a.gates_enabled = a.gates_enabled && p.gates_enabled;
  return a;
}

dr::DeadReckoningParams FusionPipeline::effectiveDrParams(const PipelineParams& p) {
  dr::DeadReckoningParams d = p.dr;
  d.initial_specific_force = dr::InitialSpecificForce::kExternal;
  return d;
}

void FusionPipeline::startDr(const ahrs::AhrsOutput& aligned_output) {
  const ahrs::AhrsState& s = ahrs_.state();
  // What the accelerometer read at rest, seen in the navigation frame (bias and scale error
  // included, as eq. 14 wants); the alignment attitude is the bias model's reference.
  acc_nav0_m_s2_ = s.gravity_ref_m_s2 * s.up_nav;
  C_ref_nav_body_ = aligned_output.C_nav_body;
  dr_.setInitialSpecificForce(acc_nav0_m_s2_, C_ref_nav_body_);
  dr_started_ = true;
  level_ = false;  // the level-platform test starts at the next sample
  tilt_rate_lp_rad_s_ = 0.0;
  suspended_ = false;
}

bool FusionPipeline::onLevelPlatform(const ImuSample& imu) {
  // The AHRS's previous accepted cycle: its time, attitude and gyro bias.
  const ahrs::AhrsState& s = ahrs_.state();
  const double dt_s = imu.t_s - s.t_last_imu_s;
  const Eigen::Matrix3d& C_nav_body = s.last_output.C_nav_body;
  const Eigen::Vector3d& up_nav = s.up_nav;
  // Rate about horizontal navigation axes: what tilts the body (yaw turns do not).
  const Eigen::Vector3d rate_nav =
      C_nav_body * (imu.gyro_body_rad_s - s.last_output.gyro_bias_rad_s);
  const double tilt_rate_rad_s = (rate_nav - rate_nav.dot(up_nav) * up_nav).norm();
  if (!(dt_s > 0.0) || dt_s > params_.ahrs.max_imu_gap_s || !std::isfinite(tilt_rate_rad_s)) {
    level_ = false;  // a gap or a bad sample: start the test again
    tilt_rate_lp_rad_s_ = std::isfinite(tilt_rate_rad_s) ? tilt_rate_rad_s : 0.0;
    return false;
  }
  const double alpha = dt_s / (params_.platform_tilt_rate_tau_s + dt_s);
  tilt_rate_lp_rad_s_ += alpha * (tilt_rate_rad_s - tilt_rate_lp_rad_s_);
  const Eigen::Vector3d up_body = C_nav_body.transpose() * up_nav;
  const Eigen::Vector3d up_body_aligned = C_ref_nav_body_.transpose() * up_nav;
  const double tilt_rad = std::acos(std::clamp(up_body.dot(up_body_aligned), -1.0, 1.0));
  const bool level = tilt_rad <= params_.platform_max_tilt_rad &&
                     tilt_rate_lp_rad_s_ <= params_.platform_max_tilt_rate_rad_s;
  if (level && !level_)
    level_since_s_ = imu.t_s;
  level_ = level;
  return level && imu.t_s - level_since_s_ >= params_.platform_holdoff_s;
}

bool FusionPipeline::suspendAccelerometer(const ImuSample& imu) {
  if (!params_.suspend_acc_while_moving || params_.ahrs.mode != ahrs::AhrsMode::kMekf ||
      !dr_started_)
    return false;
  const bool level = onLevelPlatform(imu);  // updated every sample, moving or not
  const bool moving = !last_dr_.zupt;
  bool suspend = moving && level;
  if (moving && !level)
    ++counters_.acc_off_platform;
  if (suspend && !suspended_)
    suspended_since_s_ = imu.t_s;
  if (suspend && imu.t_s - suspended_since_s_ > params_.max_acc_suspension_s) {
    ++counters_.acc_suspension_expired;
    return false;  // suspended_ stays true: the accelerometer stays in until the next stop
  }
  suspended_ = suspend;
  if (suspend)
    ++counters_.acc_suspended;
  return suspend;
}

FusionSample FusionPipeline::processImu(const ImuSample& imu) {
  ++counters_.imu_samples;
  FusionSample out;
  out.t_s = imu.t_s;
  out.acc_suspended = suspendAccelerometer(imu);
  out.ahrs = ahrs_.updateImu(imu, out.acc_suspended);
  if (!out.ahrs.input_ok) {
    ++counters_.imu_rejected;
    out.dr = last_dr_;
    out.dr.t_s = imu.t_s;
    out.dr_active = drActive();
    return out;
  }
  if (usesZuptIns()) {
    updateZuptIns(imu, out);
    return out;
  }
  if (out.ahrs.aligned && !dr_started_)
    startDr(out.ahrs);
  out.dr_active = dr_started_;
  if (!dr_started_)
    return out;
  const Eigen::Vector3d gyro_rad_s = imu.gyro_body_rad_s - out.ahrs.gyro_bias_rad_s;
  out.dr = dr_.update(imu.t_s, out.ahrs.C_nav_body, imu.acc_body_m_s2, gyro_rad_s);
  countDr(out.dr);
  return out;
}

void FusionPipeline::updateZuptIns(const ImuSample& imu, FusionSample& out) {
  // The raw IMU: the INS estimates its own biases and attitude.
  out.dr = ins_.update(imu.t_s, imu.acc_body_m_s2, imu.gyro_body_rad_s);
  out.dr_active = ins_.aligned();
  if (out.dr_active)
    countDr(out.dr);
}

void FusionPipeline::countDr(const dr::DeadReckoningOutput& dr) {
  if (dr.status != dr::InputStatus::kOk) {
    ++counters_.dr_rejected;
    return;
  }
  ++counters_.dr_samples;
  if (dr.zupt)
    ++counters_.zupt_samples;
  last_dr_ = dr;
}

void FusionPipeline::processMag(const MagSample& raw_mag) {
  ++counters_.mag_samples;
  MagSample mag = raw_mag;
  if (params_.mag_calibration)
    mag.mag_sensor_uT = params_.mag_calibration->apply(raw_mag.mag_sensor_uT);
  if (!ahrs_.updateMag(mag))
    ++counters_.mag_rejected;
}

void FusionPipeline::setParams(const PipelineParams& params) {
  const bool ahrs_changed =
      !sameAhrsParams(effectiveAhrsParams(params), effectiveAhrsParams(params_));
  const bool dr_changed = !dr::sameParams(effectiveDrParams(params), effectiveDrParams(params_));
  params_ = params;
  if (ahrs_changed) {
    ahrs_ = ahrs::Ahrs(effectiveAhrsParams(params_));
    dr_ = dr::DeadReckoning(effectiveDrParams(params_));
    ins_ = dr::ZuptIns(params_.dr);
    dr_started_ = false;
    last_dr_ = {};
    ++counters_.reinitialisations;
  } else if (dr_changed) {
    dr_ = dr::DeadReckoning(effectiveDrParams(params_));
    ins_ = dr::ZuptIns(params_.dr);  // aligns again at the next still window
    last_dr_ = {};
    if (dr_started_)
      dr_.setInitialSpecificForce(acc_nav0_m_s2_, C_ref_nav_body_);
  }
}

void FusionPipeline::reinitialise() {
  ahrs_.reset();
  dr_.reset();
  ins_.reset();
  dr_started_ = false;
  last_dr_ = {};
  ++counters_.reinitialisations;
}

void FusionPipeline::resetTrack() {
  ins_.resetTrack();
  dr_.reset();
  last_dr_ = {};
  if (dr_started_)
    dr_.setInitialSpecificForce(acc_nav0_m_s2_, C_ref_nav_body_);
  ++counters_.track_resets;
}

}  // namespace sins::pipeline
