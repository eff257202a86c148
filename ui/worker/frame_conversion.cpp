#include "ui/worker/frame_conversion.hpp"

#include <bit>

namespace sins::ui {

pipeline::PipelineParams toPipelineParams(const FusionSettings& s,
                                          const pipeline::PipelineParams& base) {
  pipeline::PipelineParams p = base;
  p.ahrs.mode = s.ahrs_mode == AhrsMode::kSeed ? ahrs::AhrsMode::kSeed : ahrs::AhrsMode::kMekf;
  switch (s.nav_frame) {
    case NavFrameChoice::kInitial:
      p.ahrs.frame = ahrs::NavFrame::kInitialBody;
      break;
    case NavFrameChoice::kEnu:
      p.ahrs.frame = ahrs::NavFrame::kEnu;
      break;
    case NavFrameChoice::kNed:
      p.ahrs.frame = ahrs::NavFrame::kNed;
      break;
  }
  p.ahrs.acc_norm_tolerance_m_s2 = s.acc_gate_tolerance_m_s2;
  p.ahrs.mag_norm_tolerance_uT = s.mag_gate_tolerance_uT;
  p.ahrs.dip_tolerance_rad = s.mag_dip_tolerance_deg * kDegToRad;

  if (!s.zupt_enabled) {
    p.dr.zupt_mode = dr::ZuptMode::kOff;
  } else {
    switch (s.zupt_detector) {
      case ZuptDetector::kAccMagnitude:
        p.dr.zupt_mode = dr::ZuptMode::kDetector;
        p.dr.detector.type = dr::DetectorType::kAccMagnitude;
        break;
      case ZuptDetector::kGyroNorm:
        p.dr.zupt_mode = dr::ZuptMode::kDetector;
        p.dr.detector.type = dr::DetectorType::kAngularRateEnergy;
        break;
      case ZuptDetector::kAccVariance:
        p.dr.zupt_mode = dr::ZuptMode::kDetector;
        p.dr.detector.type = dr::DetectorType::kAccMovingVariance;
        break;
      case ZuptDetector::kCombined:
        p.dr.zupt_mode = dr::ZuptMode::kKinematicRules;  // the article's two rules together
        break;
    }
  }
  p.dr.baseline_cancellation = s.baseline_cancellation;
  return p;
}

AppliedParams summarise(const pipeline::PipelineParams& p, const pipeline::PipelineCounters& c) {
  AppliedParams a;
  a.mag_calibration_set = p.mag_calibration.has_value();
  if (p.mag_calibration)
    for (int k = 0; k < 3; ++k)
      a.mag_hard_iron_uT[std::size_t(k)] = p.mag_calibration->hard_iron_uT[k];
  a.ahrs_mode =
      p.ahrs.mode == ahrs::AhrsMode::kSeed ? QStringLiteral("seed") : QStringLiteral("mekf");
  switch (p.ahrs.frame) {
    case ahrs::NavFrame::kInitialBody:
      a.nav_frame = QStringLiteral("initial");
      break;
    case ahrs::NavFrame::kEnu:
      a.nav_frame = QStringLiteral("enu");
      break;
    case ahrs::NavFrame::kNed:
      a.nav_frame = QStringLiteral("ned");
      break;
  }
  a.acc_norm_tolerance_m_s2 = p.ahrs.acc_norm_tolerance_m_s2;
  a.mag_norm_tolerance_uT = p.ahrs.mag_norm_tolerance_uT;
  a.dip_tolerance_deg = p.ahrs.dip_tolerance_rad / kDegToRad;
  a.zupt_mode = int(p.dr.zupt_mode);
  a.detector_type = int(p.dr.detector.type);
  a.baseline_cancellation = p.dr.baseline_cancellation;
  a.reinitialisations = c.reinitialisations;
  return a;
}

GateState toGateState(ahrs::GateDecision d) {
  using ahrs::GateDecision;
  switch (d) {
    case GateDecision::kUsed:
      return GateState::kUsed;
    case GateDecision::kRejectedNorm:
    case GateDecision::kRejectedBadInput:
      return GateState::kRejectedMagnitude;
    case GateDecision::kRejectedDip:
      return GateState::kRejectedDip;
    case GateDecision::kRejectedInnovation:
      return GateState::kRejectedInnovation;
    case GateDecision::kNoHorizontal:
      return GateState::kNoHeading;
    case GateDecision::kHoldOff:
      return GateState::kRejectedRecovering;
    case GateDecision::kSuspendedMotion:
      return GateState::kSuspendedMotion;
    case GateDecision::kNoSample:
    case GateDecision::kNotAligned:
    case GateDecision::kDisabled:
    case GateDecision::kStale:
    case GateDecision::kUnusedNoAcc:
      return GateState::kNotAvailable;
  }
  return GateState::kNotAvailable;
}

ZuptRule toZuptRule(std::uint8_t bits) {
  const std::uint8_t rules = bits & std::uint8_t(dr::kZuptAccelerationUnchanged |
                                                 dr::kZuptVelocityUnchanged | dr::kZuptDetector);
  if (rules == 0)
    return ZuptRule::kNone;
  if (std::popcount(rules) > 1)
    return ZuptRule::kCombined;
  if (rules & dr::kZuptAccelerationUnchanged)
    return ZuptRule::kAccMagnitude;
  if (rules & dr::kZuptDetector)
    return ZuptRule::kAccVariance;
  return ZuptRule::kCombined;  // velocity unchanged: the article's second kinematic rule
}

namespace {
void copy3(const Eigen::Vector3d& v, std::array<double, 3>& out) {
  out = {v.x(), v.y(), v.z()};
}
}  // namespace

FusionFrame toFusionFrame(const pipeline::FusionSample& s, const ImuSample& imu,
                          const Eigen::Vector3d& last_mag_uT) {
  FusionFrame f;
  f.t_s = s.t_s;
  const Quat& q = s.ahrs.q_nav_body;
  f.q_nav_body = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Matrix3d& C = s.ahrs.C_nav_body;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      f.C_nav_body[std::size_t(r * 3 + c)] = C(r, c);
  f.roll_rad = s.ahrs.euler.roll_rad;
  f.pitch_rad = s.ahrs.euler.pitch_rad;
  f.yaw_rad = s.ahrs.euler.yaw_rad;
  copy3(s.ahrs.gyro_bias_rad_s, f.gyro_bias_body_rad_s);
  f.acc_gate = toGateState(s.ahrs.acc_gate);
  f.mag_gate = toGateState(s.ahrs.mag_gate);

  copy3(s.dr.acc_nav_raw_m_s2, f.acc_nav_raw_m_s2);
  copy3(s.dr.baseline_nav_m_s2, f.acc_nav_baseline_m_s2);
  copy3(s.dr.acc_nav_corrected_m_s2, f.acc_nav_corrected_m_s2);
  copy3(s.dr.vel_nav_m_s, f.vel_nav_m_s);
  copy3(s.dr.pos_nav_m, f.pos_nav_m);
  f.zupt_active = s.dr_active && s.dr.zupt;
  f.zupt_rule = f.zupt_active ? toZuptRule(s.dr.zupt_rules) : ZuptRule::kNone;

  // Gravity in nav = -a_n0 = -(C a_b - a_raw) once the DR runs; before, the measured -C a_b.
  const Eigen::Vector3d f_nav = C * imu.acc_body_m_s2;
  copy3(s.dr_active ? Eigen::Vector3d(-(f_nav - s.dr.acc_nav_raw_m_s2)) : Eigen::Vector3d(-f_nav),
        f.gravity_nav_m_s2);
  copy3(C * last_mag_uT, f.mag_nav_uT);
  return f;
}

}  // namespace sins::ui
