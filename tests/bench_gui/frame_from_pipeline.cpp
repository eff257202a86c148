#include "tests/bench_gui/frame_from_pipeline.hpp"

namespace sins::benchgui {

namespace {

void copy3(const Eigen::Vector3d& v, std::array<double, 3>& out) {
  out = {v.x(), v.y(), v.z()};
}

}  // namespace

ui::GateState gateState(ahrs::GateDecision d) {
  using ahrs::GateDecision;
  switch (d) {
    case GateDecision::kUsed:
      return ui::GateState::kUsed;
    case GateDecision::kRejectedNorm:
      return ui::GateState::kRejectedMagnitude;
    case GateDecision::kRejectedDip:
      return ui::GateState::kRejectedDip;
    case GateDecision::kRejectedInnovation:
      return ui::GateState::kRejectedInnovation;
    case GateDecision::kHoldOff:
      return ui::GateState::kRejectedRecovering;
    default:
      return ui::GateState::kNotAvailable;
  }
}

ui::FusionFrame frameFromPipeline(const pipeline::FusionSample& s, const ImuSample& imu) {
  ui::FusionFrame f;
  f.t_s = s.t_s;
  const auto& a = s.ahrs;
  f.q_nav_body = {a.q_nav_body.w(), a.q_nav_body.x(), a.q_nav_body.y(), a.q_nav_body.z()};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      f.C_nav_body[static_cast<std::size_t>(3 * r + c)] = a.C_nav_body(r, c);
  f.roll_rad = a.euler.roll_rad;
  f.pitch_rad = a.euler.pitch_rad;
  f.yaw_rad = a.euler.yaw_rad;
  copy3(a.gyro_bias_rad_s, f.gyro_bias_body_rad_s);
  f.acc_gate = gateState(a.acc_gate);
  f.mag_gate = gateState(a.mag_gate);
  copy3(s.dr.acc_nav_raw_m_s2, f.acc_nav_raw_m_s2);
  copy3(s.dr.baseline_nav_m_s2, f.acc_nav_baseline_m_s2);
  copy3(s.dr.acc_nav_corrected_m_s2, f.acc_nav_corrected_m_s2);
  copy3(s.dr.vel_nav_m_s, f.vel_nav_m_s);
  copy3(s.dr.pos_nav_m, f.pos_nav_m);
  f.zupt_active = s.dr.zupt;
  f.zupt_rule = s.dr.zupt ? ui::ZuptRule::kCombined : ui::ZuptRule::kNone;
  copy3(a.C_nav_body * imu.acc_body_m_s2, f.gravity_nav_m_s2);
  return f;
}

}  // namespace sins::benchgui
