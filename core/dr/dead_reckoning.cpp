#include "core/dr/dead_reckoning.hpp"

#include <cmath>

namespace sins::dr {

const char* inputStatusText(InputStatus status) {
  switch (status) {
    case InputStatus::kOk:
      return "ok";
    case InputStatus::kNonFinite:
      return "NaN or Inf in time, attitude, acceleration or angular rate";
    case InputStatus::kNotRotation:
      return "attitude matrix C_nav_body is not a rotation (orthonormal, det +1)";
    case InputStatus::kTimeNotIncreasing:
      return "time stamp not after the previous sample";
  }
  return "unknown";
}

double UnchangedRun::update(double t_s, const Eigen::Vector3d& x, double threshold,
                            UnchangedReference reference) {
  if (count > 0) {
    const Eigen::Vector3d ref = reference == UnchangedReference::kRunStart ? first : sum / count;
    if ((x - ref).norm() > threshold) {
      count = 0;
    }
  }
  if (count == 0) {
    start_t_s = std::isfinite(first_run_start_t_s) ? std::min(t_s, first_run_start_t_s) : t_s;
    first_run_start_t_s = std::numeric_limits<double>::quiet_NaN();
    sum.setZero();
    first = x;
  }
  sum += x;
  ++count;
  return t_s - start_t_s;
}

DeadReckoning::DeadReckoning(const DeadReckoningParams& params)
    : params_(params), detector_(params.detector) {
  reset();
}

void DeadReckoning::reset() {
  state_ = DeadReckoningState{};
  state_.baseline = makeBaselineState(params_);
  detector_.reset();
  switch (params_.initial_specific_force) {
    case InitialSpecificForce::kEarthEnu:
      setInitialSpecificForce({0.0, 0.0, kStandardGravity_m_s2});
      break;
    case InitialSpecificForce::kEarthNed:
      setInitialSpecificForce({0.0, 0.0, -kStandardGravity_m_s2});
      break;
    case InitialSpecificForce::kEstimateAtStart:
    case InitialSpecificForce::kExternal:
      break;
  }
}

void DeadReckoning::assumeStillSince(double t_s) {
  state_.acc_run.first_run_start_t_s = t_s;
  state_.vel_run.first_run_start_t_s = t_s;
}

void DeadReckoning::setInitialSpecificForce(const Eigen::Vector3d& acc_nav0_m_s2,
                                            const Eigen::Matrix3d& C_ref_nav_body) {
  state_.acc_nav0_m_s2 = acc_nav0_m_s2;
  state_.baseline.C_ref_nav_body = C_ref_nav_body;
  state_.aligned = true;
  if (params_.detector.gravity_m_s2 <= 0.0) {
    // Earth frames give exactly g; a measured a_n0 gives what this accelerometer reads for it.
    detector_.setGravity(acc_nav0_m_s2.norm());
  }
}

InputStatus DeadReckoning::validate(double t_s, const Eigen::Matrix3d& C,
                                    const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro) const {
  if (!std::isfinite(t_s) || !C.allFinite() || !acc.allFinite() || !gyro.allFinite()) {
    return InputStatus::kNonFinite;
  }
  constexpr double kTol = 1e-3;
  if ((C.transpose() * C - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kTol ||
      std::abs(C.determinant() - 1.0) > kTol) {
    return InputStatus::kNotRotation;
  }
  if (state_.samples > 0 && t_s <= state_.t_prev_s) {
    return InputStatus::kTimeNotIncreasing;
  }
  return InputStatus::kOk;
}

// Averages C_b^n a_b over the static period at start; returns true once a_n0 is known.
bool DeadReckoning::align(double t_s, const Eigen::Matrix3d& C_nav_body,
                          const Eigen::Vector3d& acc_nav_m_s2,
                          const Eigen::Vector3d& gyro_body_rad_s) {
  if (state_.aligned) {
    return true;
  }
  if (params_.initial_specific_force != InitialSpecificForce::kEstimateAtStart) {
    return false;  // kExternal: wait for setInitialSpecificForce
  }
  if (state_.alignment_count == 0) {
    state_.alignment_start_t_s = t_s;
  }
  state_.alignment_sum_m_s2 += acc_nav_m_s2;
  state_.alignment_sum_C += C_nav_body;
  state_.alignment_sum_gyro_rad_s += gyro_body_rad_s;
  ++state_.alignment_count;
  if (t_s - state_.alignment_start_t_s >= params_.alignment_duration_s) {
    if (params_.detector.remove_gyro_bias) {
      detector_.setGyroBias(state_.alignment_sum_gyro_rad_s / state_.alignment_count);
    }
    // The mean attitude is close to a rotation over a static period; the bias model only needs
    // it to first order.
    setInitialSpecificForce(state_.alignment_sum_m_s2 / state_.alignment_count,
                            state_.alignment_sum_C / state_.alignment_count);
  }
  return false;  // this sample belongs to the alignment
}

Eigen::Vector3d DeadReckoning::limitAcceleration(const Eigen::Vector3d& acc, bool* limited) const {
  const double n = acc.norm();
  *limited = params_.acc_limit_mode != AccLimitMode::kOff && n > params_.max_acc_m_s2;
  if (!*limited) {
    return acc;
  }
  if (params_.acc_limit_mode == AccLimitMode::kClip) {
    return acc * (params_.max_acc_m_s2 / n);
  }
  return Eigen::Vector3d::Zero();  // kReject: the sample is noise
}

void DeadReckoning::feedBaseline(double t_s, double dt, bool stationary,
                                 const Eigen::Matrix3d& C_nav_body,
                                 const Eigen::Vector3d& acc_nav_raw_m_s2) {
  auto& pending = state_.baseline_pending;
  if (!stationary) {
    pending.clear();  // the tail of the zero-velocity period may have been motion already
    return;
  }
  pending.push_back({t_s, dt, C_nav_body, acc_nav_raw_m_s2});
  while (!pending.empty() && pending.front().t_s <= t_s - params_.baseline_guard_s) {
    const auto& old = pending.front();
    updateBaseline(state_.baseline, params_, old.dt_s, old.C_nav_body, old.acc_nav_raw_m_s2);
    pending.pop_front();
  }
}

DeadReckoningOutput DeadReckoning::update(double t_s, const Quat& q_nav_body,
                                          const Eigen::Vector3d& acc_body_m_s2,
                                          const Eigen::Vector3d& gyro_body_rad_s) {
  return update(t_s, dcmFromQuat(q_nav_body), acc_body_m_s2, gyro_body_rad_s);
}

DeadReckoningOutput DeadReckoning::update(double t_s, const Eigen::Matrix3d& C_nav_body,
                                          const Eigen::Vector3d& acc_body_m_s2,
                                          const Eigen::Vector3d& gyro_body_rad_s, bool at_rest) {
  DeadReckoningState& s = state_;
  DeadReckoningOutput out;
  out.t_s = t_s;
  out.status = validate(t_s, C_nav_body, acc_body_m_s2, gyro_body_rad_s);
  if (out.status != InputStatus::kOk) {
    ++s.rejected_samples;
    out.vel_nav_m_s = s.vel_nav_m_s;
    out.pos_nav_m = s.pos_nav_m;
    out.distance_m = s.distance_m;
    out.baseline_nav_m_s2 = s.baseline_nav_m_s2;
    return out;
  }
  ++s.samples;

  const bool detector_stationary = detector_.update(acc_body_m_s2, gyro_body_rad_s);
  out.detector_statistic = detector_.statistic();

  const Eigen::Vector3d acc_nav = C_nav_body * acc_body_m_s2;
  if (!align(t_s, C_nav_body, acc_nav, gyro_body_rad_s)) {
    s.t_prev_s = t_s;
    s.has_previous = false;  // integration starts with the first aligned sample
    out.zupt = true;
    out.zupt_rules = kZuptAligning;
    return out;
  }

  // eq. 14, then baseline shift, vertical constraint and the |a| rule.
  out.acc_nav_raw_m_s2 = acc_nav - s.acc_nav0_m_s2;
  Eigen::Vector3d acc = out.acc_nav_raw_m_s2;
  if (params_.baseline_cancellation) {
    s.baseline_nav_m_s2 = baselineNav(s.baseline, params_, C_nav_body);
    acc -= s.baseline_nav_m_s2;
  }
  if (params_.constrain_vertical) {
    acc.z() = 0.0;
  }
  acc = limitAcceleration(acc, &out.acc_limited);
  s.limited_samples += out.acc_limited ? 1 : 0;
  out.acc_nav_corrected_m_s2 = acc;

  const double dt = s.has_previous ? t_s - s.t_prev_s : 0.0;
  out.gap = s.has_previous && dt > params_.max_step_s;
  s.gaps += out.gap ? 1 : 0;
  const bool integrate = s.has_previous && !out.gap;

  // ZUPT decision from the acceleration (before integrating).
  const bool use_rules = params_.zupt_mode == ZuptMode::kKinematicRules ||
                         params_.zupt_mode == ZuptMode::kRulesOrDetector;
  const bool use_detector =
      params_.zupt_mode == ZuptMode::kDetector || params_.zupt_mode == ZuptMode::kRulesOrDetector;
  if (!integrate || params_.acc_unchanged_smoothing_s <= 0.0) {
    s.acc_smoothed_m_s2 = acc;
  } else {
    const double alpha = 1.0 - std::exp(-dt / params_.acc_unchanged_smoothing_s);
    s.acc_smoothed_m_s2 += alpha * (acc - s.acc_smoothed_m_s2);
  }
  out.acc_unchanged_s = s.acc_run.update(
      t_s, s.acc_smoothed_m_s2, params_.acc_unchanged_threshold_m_s2, params_.unchanged_reference);
  std::uint8_t rules = kZuptNone;
  if (use_rules && params_.acc_unchanged_duration_s > 0.0 &&
      out.acc_unchanged_s > params_.acc_unchanged_duration_s) {
    rules |= kZuptAccelerationUnchanged;
  }
  if (use_detector && detector_stationary) {
    rules |= kZuptDetector;
  }
  if (at_rest) {
    rules |= kZuptCallerAtRest;
  }

  // Integrate.
  const Eigen::Vector3d vel_prev = s.vel_nav_m_s;
  Eigen::Vector3d vel = vel_prev;
  if (integrate) {
    const bool first_order = params_.integration == Integration::kTrapezoidal;
    vel += first_order ? Eigen::Vector3d(0.5 * (s.acc_prev_m_s2 + acc) * dt)
                       : Eigen::Vector3d(s.acc_prev_m_s2 * dt);
  }
  if (params_.constrain_vertical) {
    vel.z() = 0.0;
  }
  // The velocity rule watches free-running velocity only: while another rule holds v at zero
  // its run restarts (a stale run would otherwise fire just as motion begins).
  if (rules != kZuptNone) {
    s.vel_run = UnchangedRun{};
  }
  out.vel_unchanged_s =
      s.vel_run.update(t_s, vel, params_.vel_unchanged_threshold_m_s, params_.unchanged_reference);
  if (rules == kZuptNone && use_rules && params_.vel_unchanged_duration_s > 0.0 &&
      out.vel_unchanged_s > params_.vel_unchanged_duration_s) {
    rules |= kZuptVelocityUnchanged;
    // One-shot: the reset starts a new run. Held resets would latch, since a velocity pinned to
    // zero never leaves the band around zero.
    s.vel_run = UnchangedRun{};
  }
  out.zupt = rules != kZuptNone;
  out.zupt_rules = rules;
  if (out.zupt) {
    vel.setZero();
    ++s.zupt_samples;
  }
  if (integrate) {
    const Eigen::Vector3d step = params_.integration == Integration::kTrapezoidal
                                     ? Eigen::Vector3d(0.5 * (vel_prev + vel) * dt)
                                     : Eigen::Vector3d(vel_prev * dt);
    s.pos_nav_m += step;
    s.distance_m += step.norm();
  }
  if (params_.constrain_vertical) {
    s.pos_nav_m.z() = 0.0;
  }

  // Baseline shift: while the velocity is known to be zero, the true acceleration is zero too,
  // so the raw a_n is the baseline. Exponential forgetting, rate-independent.
  if (params_.baseline_cancellation) {
    predictBaseline(s.baseline, params_, dt);
    feedBaseline(t_s, dt, out.zupt && integrate, C_nav_body, out.acc_nav_raw_m_s2);
  }

  s.vel_nav_m_s = vel;
  s.acc_prev_m_s2 = acc;
  s.t_prev_s = t_s;
  s.has_previous = true;
  out.vel_nav_m_s = s.vel_nav_m_s;
  out.pos_nav_m = s.pos_nav_m;
  out.distance_m = s.distance_m;
  out.baseline_nav_m_s2 = s.baseline_nav_m_s2;
  return out;
}

}  // namespace sins::dr
