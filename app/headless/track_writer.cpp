#include "app/headless/track_writer.hpp"

#include <QJsonArray>

#include <charconv>
#include <cmath>

#include "app/headless/command_support.hpp"

namespace sins::headless {
namespace {

/// One row is formatted into a stack buffer and appended once (no per-number string growth).
constexpr int kColumns = 35;
constexpr int kMaxRowChars = kColumns * (kMaxFixedChars + 1) + 1;

char* add(char* p, double v, int decimals) {
  p = writeFixed(p, v, decimals);
  *p++ = ',';
  return p;
}

char* addInt(char* p, unsigned v) {
  p = std::to_chars(p, p + 16, v).ptr;
  *p++ = ',';
  return p;
}

QJsonArray vec(const Eigen::Vector3d& v) {
  return QJsonArray{v.x(), v.y(), v.z()};
}

bool finiteSample(const pipeline::FusionSample& s) {
  return std::isfinite(s.t_s) && s.ahrs.q_nav_body.coeffs().allFinite() &&
         s.ahrs.gyro_bias_rad_s.allFinite() && s.dr.pos_nav_m.allFinite() &&
         s.dr.vel_nav_m_s.allFinite();
}

}  // namespace

std::string trackCsvHeader() {
  return "t,qw,qx,qy,qz,roll,pitch,yaw,c11,c12,c13,c21,c22,c23,c31,c32,c33,px,py,pz,vx,vy,vz,"
         "aligned,dr_active,acc_gate,mag_gate,acc_used,mag_used,at_rest,zupt,zupt_rules,bgx,bgy,"
         "bgz\n";
}

// Decimals per column (documented in docs/headless.md): t 6 (1 us), q 9, Euler 4 (1e-4 deg), DCM
// 9, position and velocity 6 (1 um, 1 um/s), gyro bias 9 (1e-9 rad/s).
void appendTrackRow(std::string& out, const pipeline::FusionSample& s) {
  const auto& a = s.ahrs;
  char row[kMaxRowChars];
  char* p = row;
  p = add(p, s.t_s, 6);
  p = add(p, a.q_nav_body.w(), 9);
  p = add(p, a.q_nav_body.x(), 9);
  p = add(p, a.q_nav_body.y(), 9);
  p = add(p, a.q_nav_body.z(), 9);
  p = add(p, a.euler.roll_rad * kRadToDeg, 4);
  p = add(p, a.euler.pitch_rad * kRadToDeg, 4);
  p = add(p, a.euler.yaw_rad * kRadToDeg, 4);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      p = add(p, a.C_nav_body(r, c), 9);
  for (int i = 0; i < 3; ++i)
    p = add(p, s.dr.pos_nav_m[i], 6);
  for (int i = 0; i < 3; ++i)
    p = add(p, s.dr.vel_nav_m_s[i], 6);
  p = addInt(p, a.aligned ? 1u : 0u);
  p = addInt(p, s.dr_active ? 1u : 0u);
  p = addInt(p, static_cast<unsigned>(a.acc_gate));
  p = addInt(p, static_cast<unsigned>(a.mag_gate));
  p = addInt(p, a.acc_used ? 1u : 0u);
  p = addInt(p, a.mag_used ? 1u : 0u);
  p = addInt(p, a.at_rest ? 1u : 0u);
  p = addInt(p, s.dr.zupt ? 1u : 0u);
  p = addInt(p, s.dr.zupt_rules);
  p = add(p, a.gyro_bias_rad_s.x(), 9);
  p = add(p, a.gyro_bias_rad_s.y(), 9);
  p = add(p, a.gyro_bias_rad_s.z(), 9);
  p[-1] = '\n';  // the last column's comma
  out.append(row, p);
}

void TrackStats::add(const pipeline::FusionSample& s) {
  if (rows_ == 0)
    t_first_s_ = s.t_s;
  ++rows_;
  if (!finiteSample(s))
    ++non_finite_rows_;
  if (!s.ahrs.input_ok)
    ++input_rejected_rows_;
  if (s.dr.zupt)
    ++zupt_rows_;
  if (s.ahrs.aligned && !aligned_) {
    aligned_ = true;
    aligned_at_rest_ = s.ahrs.aligned_at_rest;
    t_aligned_s_ = s.t_s;
  }
  if (s.dr_active && std::isfinite(s.dr.vel_nav_m_s.norm()))
    max_speed_m_s_ = std::max(max_speed_m_s_, s.dr.vel_nav_m_s.norm());
  last_ = s;
}

QJsonObject TrackStats::toJson() const {
  QJsonObject o;
  o[QStringLiteral("rows")] = static_cast<double>(rows_);
  o[QStringLiteral("non_finite_rows")] = static_cast<double>(non_finite_rows_);
  o[QStringLiteral("input_rejected_rows")] = static_cast<double>(input_rejected_rows_);
  o[QStringLiteral("t_first_s")] = t_first_s_;
  o[QStringLiteral("t_last_s")] = last_.t_s;
  o[QStringLiteral("aligned")] = aligned_;
  o[QStringLiteral("aligned_at_rest")] = aligned_at_rest_;
  if (aligned_)
    o[QStringLiteral("t_aligned_s")] = t_aligned_s_;
  const auto& e = last_.ahrs.euler;
  o[QStringLiteral("final_roll_pitch_yaw_deg")] =
      QJsonArray{e.roll_rad * kRadToDeg, e.pitch_rad * kRadToDeg, e.yaw_rad * kRadToDeg};
  const auto& q = last_.ahrs.q_nav_body;
  o[QStringLiteral("final_q_nav_body_wxyz")] = QJsonArray{q.w(), q.x(), q.y(), q.z()};
  o[QStringLiteral("final_gyro_bias_rad_s")] = vec(last_.ahrs.gyro_bias_rad_s);
  o[QStringLiteral("final_position_m")] = vec(last_.dr.pos_nav_m);
  o[QStringLiteral("final_velocity_m_s")] = vec(last_.dr.vel_nav_m_s);
  o[QStringLiteral("distance_m")] = last_.dr.distance_m;
  o[QStringLiteral("max_speed_m_s")] = max_speed_m_s_;
  o[QStringLiteral("zupt_fraction")] =
      rows_ == 0 ? 0.0 : static_cast<double>(zupt_rows_) / static_cast<double>(rows_);
  return o;
}

namespace {

/// The foot-mounted navigator: when and how it aligned, and its update counters.
QJsonObject zuptInsJson(const dr::ZuptIns& ins) {
  const auto n = [](std::uint64_t v) { return static_cast<double>(v); };
  const dr::ZuptInsAlignment& al = ins.state().alignment;
  QJsonObject alignment;
  alignment[QStringLiteral("aligned")] = al.done;
  if (al.done) {
    alignment[QStringLiteral("how")] = al.still_at_start
                                           ? QStringLiteral("still from the start")
                                           : QStringLiteral("first still window after motion");
    alignment[QStringLiteral("t_s")] = al.t_s;
    alignment[QStringLiteral("window_start_t_s")] = al.window_start_t_s;
    alignment[QStringLiteral("window_samples")] = al.samples;
    alignment[QStringLiteral("still_at_start")] = al.still_at_start;
    alignment[QStringLiteral("skipped_s")] = al.skipped_s;
    alignment[QStringLiteral("gravity_m_s2")] = al.gravity_m_s2;
    alignment[QStringLiteral("gyro_bias_measured")] = al.gyro_bias_measured;
  }
  const dr::ZuptInsCounters& c = ins.state().counters;
  const dr::ZeroVelocityDetector& d = ins.detector();
  QJsonObject o;
  o[QStringLiteral("alignment")] = alignment;
  o[QStringLiteral("zupt_samples")] = n(c.zupt_samples);
  o[QStringLiteral("zero_rate_samples")] = n(c.zaru_samples);
  o[QStringLiteral("stances")] = n(c.stances);
  o[QStringLiteral("heading_drift_updates")] = n(c.hdr_updates);
  o[QStringLiteral("gaps")] = n(c.gaps);
  o[QStringLiteral("rejected_samples")] = n(c.rejected_samples);
  o[QStringLiteral("detector_sigma_acc_m_s2")] = d.sigmaAcc();
  o[QStringLiteral("detector_sigma_gyro_rad_s")] = d.sigmaGyro();
  o[QStringLiteral("detector_noise_measured")] = d.noiseMeasurements() > 0;
  o[QStringLiteral("final_gyro_bias_rad_s")] = vec(ins.state().gyro_bias_rad_s);
  o[QStringLiteral("final_acc_bias_m_s2")] = vec(ins.state().acc_bias_m_s2);
  return o;
}

}  // namespace

QJsonObject pipelineCountersJson(const pipeline::FusionPipeline& p) {
  const auto& c = p.counters();
  const auto& a = p.ahrs().counters();
  const auto n = [](std::uint64_t v) { return static_cast<double>(v); };
  QJsonObject o;
  o[QStringLiteral("imu_samples")] = n(c.imu_samples);
  o[QStringLiteral("mag_samples")] = n(c.mag_samples);
  o[QStringLiteral("imu_rejected")] = n(c.imu_rejected);
  o[QStringLiteral("mag_rejected")] = n(c.mag_rejected);
  o[QStringLiteral("dr_samples")] = n(c.dr_samples);
  o[QStringLiteral("dr_rejected")] = n(c.dr_rejected);
  o[QStringLiteral("zupt_samples")] = n(c.zupt_samples);
  o[QStringLiteral("acc_suspended")] = n(c.acc_suspended);
  o[QStringLiteral("acc_off_platform")] = n(c.acc_off_platform);
  o[QStringLiteral("acc_suspension_expired")] = n(c.acc_suspension_expired);
  o[QStringLiteral("imu_gaps")] = n(a.imu_gaps);
  o[QStringLiteral("acc_used")] = n(a.acc_used);
  o[QStringLiteral("acc_rejected")] = n(a.acc_rejected);
  o[QStringLiteral("mag_used")] = n(a.mag_used);
  o[QStringLiteral("mag_rejected_norm")] = n(a.mag_rejected_norm);
  o[QStringLiteral("mag_rejected_dip")] = n(a.mag_rejected_dip);
  o[QStringLiteral("mag_holdoff")] = n(a.mag_holdoff);
  o[QStringLiteral("mag_rejected_innovation")] = n(a.mag_rejected_innovation);
  o[QStringLiteral("mag_no_horizontal")] = n(a.mag_no_horizontal);
  o[QStringLiteral("mag_new_reference")] = n(a.mag_new_reference);
  o[QStringLiteral("mag_after_max_rejection")] = n(a.mag_after_max_rejection);
  o[QStringLiteral("mag_stale")] = n(a.mag_stale);
  o[QStringLiteral("rest_samples")] = n(a.rest_samples);
  o[QStringLiteral("rest_bias_rejected")] = n(a.rest_bias_rejected);
  if (p.usesZuptIns())
    o[QStringLiteral("zupt_ins")] = zuptInsJson(p.zuptIns());
  return o;
}

QJsonObject pipelineSettingsJson(const pipeline::PipelineParams& p, const std::string& profile) {
  QJsonObject o;
  o[QStringLiteral("mode")] = QString::fromUtf8(ahrs::toString(p.ahrs.mode));
  o[QStringLiteral("frame")] = QString::fromUtf8(ahrs::toString(p.ahrs.frame));
  o[QStringLiteral("gates")] = p.gates_enabled && p.ahrs.gates_enabled;
  o[QStringLiteral("acc_suspension")] =
      p.suspend_acc_while_moving && p.ahrs.mode == ahrs::AhrsMode::kMekf;
  o[QStringLiteral("declination_deg")] = p.ahrs.declination_rad * kRadToDeg;
  o[QStringLiteral("dr_profile")] = QString::fromStdString(profile);
  o[QStringLiteral("mag_calibration")] = p.mag_calibration.has_value();
  return o;
}

}  // namespace sins::headless
