#include "core/dr/zupt_ins.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace sins::dr {
namespace {

// Error-state blocks.
constexpr int kPos = 0;
constexpr int kVel = 3;
constexpr int kAtt = 6;
constexpr int kAccBias = 9;
constexpr int kGyroBias = 12;

double wrapPi(double a) {
  return std::remainder(a, 2.0 * kPi);
}

double headingOf(const Eigen::Matrix3d& C_nav_body) {
  return std::atan2(C_nav_body(1, 0), C_nav_body(0, 0));
}

}  // namespace

ZuptIns::ZuptIns(const DeadReckoningParams& params) : params_(params), detector_(params.detector) {
  reset();
}

void ZuptIns::reset() {
  state_ = ZuptInsState{};
  detector_.reset();
}

void ZuptIns::resetTrack() {
  state_.pos_nav_m.setZero();
  state_.vel_nav_m_s.setZero();
  state_.distance_m = 0.0;
  state_.P.block<6, 6>(kPos, kPos).setZero();
  state_.P.block<6, 9>(kPos, kAtt).setZero();
  state_.P.block<9, 6>(kAtt, kPos).setZero();
}

InputStatus ZuptIns::validate(double t_s, const Eigen::Vector3d& acc,
                              const Eigen::Vector3d& gyro) const {
  if (!std::isfinite(t_s) || !acc.allFinite() || !gyro.allFinite()) {
    return InputStatus::kNonFinite;
  }
  if (state_.have_first && t_s <= state_.t_prev_s) {
    return InputStatus::kTimeNotIncreasing;
  }
  return InputStatus::kOk;
}

DeadReckoningOutput ZuptIns::update(double t_s, const Eigen::Vector3d& acc_body_m_s2,
                                    const Eigen::Vector3d& gyro_body_rad_s) {
  ZuptInsState& s = state_;
  DeadReckoningOutput out;
  out.t_s = t_s;
  out.status = validate(t_s, acc_body_m_s2, gyro_body_rad_s);
  if (out.status != InputStatus::kOk) {
    ++s.counters.rejected_samples;
    out.vel_nav_m_s = s.vel_nav_m_s;
    out.pos_nav_m = s.pos_nav_m;
    out.distance_m = s.distance_m;
    return out;
  }
  ++s.counters.samples;
  if (!s.have_first) {
    s.have_first = true;
    s.t_first_s = t_s;
  }
  const double dt = s.has_previous ? t_s - s.t_prev_s : 0.0;
  out.gap = s.has_previous && dt > params_.max_step_s;

  if (params_.detector.remove_gyro_bias) {
    detector_.setGyroBias(s.gyro_bias_rad_s);
  }
  const bool stationary = detector_.update(acc_body_m_s2, gyro_body_rad_s);
  out.detector_statistic = detector_.statistic();
  const bool at_rest =
      stationary && detector_.angularRateEnergy() < params_.zupt_ins.zero_rate_max_energy;

  if (!s.alignment.done) {
    align(t_s, out.gap ? 0.0 : dt, stationary, acc_body_m_s2, gyro_body_rad_s);
    if (!s.alignment.done || s.alignment.t_s == t_s) {
      // This sample belongs to the alignment (or came before it).
      s.t_prev_s = t_s;
      s.gyro_prev_rad_s = gyro_body_rad_s;
      out.zupt = true;
      out.zupt_rules = kZuptAligning;
      return out;
    }
    // The still run ended at the previous sample: this one is the first to navigate.
  }

  if (out.gap) {
    ++s.counters.gaps;
  } else {
    propagate(dt, acc_body_m_s2, gyro_body_rad_s, out);
  }
  const ZuptInsParams& p = params_.zupt_ins;
  if (stationary) {
    const double r = p.zupt_velocity_sigma_m_s * p.zupt_velocity_sigma_m_s;
    Eigen::Matrix<double, 3, 15> H = Eigen::Matrix<double, 3, 15>::Zero();
    H.block<3, 3>(0, kVel).setIdentity();
    correct<3>(H, -s.vel_nav_m_s, Eigen::Matrix3d::Identity() * r);
    ++s.counters.zupt_samples;
    out.zupt = true;
    out.zupt_rules = kZuptDetector;
    if (at_rest && p.zero_rate_update) {
      const double sg = detector_.sigmaGyro();
      Eigen::Matrix<double, 3, 15> Hw = Eigen::Matrix<double, 3, 15>::Zero();
      Hw.block<3, 3>(0, kGyroBias).setIdentity();
      correct<3>(Hw, gyro_body_rad_s - s.gyro_bias_rad_s, Eigen::Matrix3d::Identity() * sg * sg);
      ++s.counters.zaru_samples;
    }
  }
  headingDriftReduction(t_s, stationary);

  s.t_prev_s = t_s;
  s.gyro_prev_rad_s = gyro_body_rad_s;
  s.has_previous = true;
  out.vel_nav_m_s = s.vel_nav_m_s;
  out.pos_nav_m = s.pos_nav_m;
  out.distance_m = s.distance_m;
  return out;
}

void ZuptIns::align(double t_s, double dt_s, bool stationary, const Eigen::Vector3d& acc,
                    const Eigen::Vector3d& gyro) {
  ZuptInsState& s = state_;
  const ZuptInsParams& p = params_.zupt_ins;
  if (!stationary) {
    // A trusted still run has just ended: align on it, as of its last sample.
    if (s.run_samples > 0 && s.t_prev_s - s.run_start_t_s >= p.alignment_min_duration_s) {
      finishAlignment(s.t_prev_s);
    }
    s.run_samples = 0;
    return;
  }
  if (s.run_samples == 0) {
    s.run_start_t_s = t_s;
    s.run_start_sample = s.counters.samples;
    s.run_acc_sum_m_s2.setZero();
    s.run_gyro_sum_rad_s.setZero();
    s.run_gyro_sum_sq_rad2_s2.setZero();
  } else {
    // Carry the sum into this sample's body frame (v_now = R(w dt)^T v_before), so a foot that
    // rolls during its stance still gives the tilt of the last sample.
    const Eigen::Vector3d w = 0.5 * (s.gyro_prev_rad_s + gyro);
    s.run_acc_sum_m_s2 =
        dcmFromQuat(quatFromRotationVector(w * dt_s)).transpose() * s.run_acc_sum_m_s2;
  }
  s.run_acc_sum_m_s2 += acc;
  s.run_gyro_sum_rad_s += gyro;
  s.run_gyro_sum_sq_rad2_s2 += gyro.cwiseAbs2();
  ++s.run_samples;
  if (t_s - s.run_start_t_s >= p.alignment_max_duration_s) {
    finishAlignment(t_s);
  }
}

void ZuptIns::finishAlignment(double t_s) {
  ZuptInsState& s = state_;
  const ZuptInsParams& p = params_.zupt_ins;
  const double n = s.run_samples;
  const Eigen::Vector3d mean_acc = s.run_acc_sum_m_s2 / n;
  s.gravity_m_s2 = mean_acc.norm();
  // At rest the specific force points up: the minimal rotation taking it to +z, then the
  // heading removed so that the body x axis points along nav x (heading 0).
  const Quat tilt = Quat::FromTwoVectors(mean_acc, Eigen::Vector3d::UnitZ());
  const double yaw = headingOf(dcmFromQuat(tilt));
  s.q_nav_body = (Quat(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ())) * tilt).normalized();
  // The gyro was at rest if its spread about the run's mean is as small as its noise (the
  // zero-rate gate's energy, in units of sigma_w^2): then that mean is the turn-on bias. The
  // energy with the bias in it cannot decide this, the bias being what is unknown.
  const Eigen::Vector3d mean_gyro = s.run_gyro_sum_rad_s / n;
  const double sigma_w = detector_.sigmaGyro();
  const double spread_energy =
      (s.run_gyro_sum_sq_rad2_s2 / n - mean_gyro.cwiseAbs2()).sum() / (sigma_w * sigma_w);
  const bool gyro_at_rest = spread_energy < p.zero_rate_max_energy;
  s.gyro_bias_rad_s = gyro_at_rest ? mean_gyro : Eigen::Vector3d::Zero();
  s.acc_bias_m_s2.setZero();
  s.pos_nav_m.setZero();
  s.vel_nav_m_s.setZero();
  s.distance_m = 0.0;

  s.P.setZero();
  const double tilt_var = p.initial_tilt_sigma_rad * p.initial_tilt_sigma_rad;
  s.P(kAtt, kAtt) = tilt_var;
  s.P(kAtt + 1, kAtt + 1) = tilt_var;
  s.P.block<3, 3>(kAccBias, kAccBias)
      .diagonal()
      .setConstant(p.initial_acc_bias_sigma_m_s2 * p.initial_acc_bias_sigma_m_s2);
  s.P.block<3, 3>(kGyroBias, kGyroBias)
      .diagonal()
      .setConstant(p.initial_gyro_bias_sigma_rad_s * p.initial_gyro_bias_sigma_rad_s);

  if (params_.detector.gravity_m_s2 <= 0.0) {
    detector_.setGravity(s.gravity_m_s2);  // what this accelerometer reads for g
  }
  ZuptInsAlignment& a = s.alignment;
  a.done = true;
  a.t_s = t_s;
  a.window_start_t_s = s.run_start_t_s;
  a.samples = s.run_samples;
  // The detector's first decision comes with the W-th sample: a run that starts there is still
  // from the start.
  a.still_at_start = s.run_start_sample <=
                     static_cast<std::uint64_t>(std::max(1, detector_.params().window_samples));
  a.skipped_s = s.run_start_t_s - s.t_first_s;
  a.gravity_m_s2 = s.gravity_m_s2;
  a.gyro_bias_measured = gyro_at_rest;
  a.gyro_bias_rad_s = s.gyro_bias_rad_s;

  s.has_previous = true;
  s.t_prev_s = t_s;
  s.was_stationary = true;
  s.have_stance_heading = true;
  s.stance_heading_rad = 0.0;
}

void ZuptIns::propagate(double dt_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyro,
                        DeadReckoningOutput& out) {
  ZuptInsState& s = state_;
  const ZuptInsParams& p = params_.zupt_ins;
  // Midpoint rate, as the AHRS integrates it.
  const Eigen::Vector3d w = 0.5 * (s.gyro_prev_rad_s + gyro) - s.gyro_bias_rad_s;
  s.q_nav_body = (s.q_nav_body * quatFromRotationVector(w * dt_s)).normalized();
  const Eigen::Matrix3d C = dcmFromQuat(s.q_nav_body);
  const Eigen::Vector3d gravity_nav(0.0, 0.0, -s.gravity_m_s2);
  const Eigen::Vector3d f_nav = C * (acc - s.acc_bias_m_s2);
  const Eigen::Vector3d a_nav = f_nav + gravity_nav;
  out.acc_nav_raw_m_s2 = C * acc + gravity_nav;
  out.acc_nav_corrected_m_s2 = a_nav;

  const Eigen::Vector3d v_new = s.vel_nav_m_s + a_nav * dt_s;
  const Eigen::Vector3d step = 0.5 * (s.vel_nav_m_s + v_new) * dt_s;
  s.pos_nav_m += step;
  s.distance_m += step.norm();
  s.vel_nav_m_s = v_new;

  // Phi = I + F dt for d/dt [dp dv dtheta dba dbg]:
  //   dp' = dv,  dv' = -[f_n]x dtheta - C dba,  dtheta' = -C dbg.
  ErrorCovariance Phi = ErrorCovariance::Identity();
  Phi.block<3, 3>(kPos, kVel) = Eigen::Matrix3d::Identity() * dt_s;
  Phi.block<3, 3>(kVel, kAtt) = -skew(f_nav) * dt_s;
  Phi.block<3, 3>(kVel, kAccBias) = -C * dt_s;
  Phi.block<3, 3>(kAtt, kGyroBias) = -C * dt_s;
  ErrorCovariance P = Phi * s.P * Phi.transpose();
  const auto add = [&](int block, double density) {
    P.block<3, 3>(block, block).diagonal().array() += density * density * dt_s;
  };
  add(kVel, p.acc_noise_m_s2_rt_hz);
  add(kAtt, p.gyro_noise_rad_s_rt_hz);
  add(kAccBias, p.acc_bias_random_walk_m_s3_rt_hz);
  add(kGyroBias, p.gyro_bias_random_walk_rad_s2_rt_hz);
  s.P = 0.5 * (P + P.transpose());
}

template <int M>
void ZuptIns::correct(const Eigen::Matrix<double, M, 15>& H,
                      const Eigen::Matrix<double, M, 1>& innovation,
                      const Eigen::Matrix<double, M, M>& R) {
  ZuptInsState& s = state_;
  const Eigen::Matrix<double, M, 15> HP = H * s.P;
  const Eigen::Matrix<double, M, M> S = HP * H.transpose() + R;
  // K = P H^T S^-1, solved (S is symmetric positive definite), never inverted.
  const Eigen::Matrix<double, 15, M> K = S.ldlt().solve(HP).transpose();
  const Eigen::Matrix<double, 15, 1> dx = K * innovation;
  const ErrorCovariance IKH = ErrorCovariance::Identity() - K * H;
  const ErrorCovariance P = IKH * s.P * IKH.transpose() + K * R * K.transpose();  // Joseph
  s.P = 0.5 * (P + P.transpose());

  s.pos_nav_m += dx.template segment<3>(kPos);
  s.vel_nav_m_s += dx.template segment<3>(kVel);
  s.q_nav_body = (quatFromRotationVector(dx.template segment<3>(kAtt)) * s.q_nav_body).normalized();
  s.acc_bias_m_s2 += dx.template segment<3>(kAccBias);
  s.gyro_bias_rad_s += dx.template segment<3>(kGyroBias);
}

void ZuptIns::headingDriftReduction(double t_s, bool stationary) {
  ZuptInsState& s = state_;
  const ZuptInsParams& p = params_.zupt_ins;
  const bool stance_start =
      stationary && !s.was_stationary && t_s - s.moving_since_s >= p.hdr_min_stride_s;
  if (!stationary && s.was_stationary) {
    s.moving_since_s = t_s;
  }
  s.was_stationary = stationary;
  if (!stance_start) {
    return;
  }
  ++s.counters.stances;
  const Eigen::Matrix3d C = dcmFromQuat(s.q_nav_body);
  const double heading = headingOf(C);
  const double change = wrapPi(heading - s.stance_heading_rad);
  if (p.heading_drift_reduction && s.have_stance_heading &&
      std::abs(change) < p.hdr_max_heading_change_rad) {
    // d(heading)/d(dtheta) for C_true = exp([dtheta]x) C.
    const double x = C(0, 0), y = C(1, 0), c20 = C(2, 0);
    const double n2 = x * x + y * y;
    Eigen::Matrix<double, 1, 15> H = Eigen::Matrix<double, 1, 15>::Zero();
    H(0, kAtt) = -x * c20 / n2;
    H(0, kAtt + 1) = -y * c20 / n2;
    H(0, kAtt + 2) = 1.0;
    Eigen::Matrix<double, 1, 1> z(-change);
    Eigen::Matrix<double, 1, 1> R(p.hdr_heading_sigma_rad * p.hdr_heading_sigma_rad);
    correct<1>(H, z, R);
    ++s.counters.hdr_updates;
  }
  s.stance_heading_rad = headingOf(dcmFromQuat(s.q_nav_body));
  s.have_stance_heading = true;
}

}  // namespace sins::dr
