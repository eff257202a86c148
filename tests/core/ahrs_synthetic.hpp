#pragma once
// Small exact generator for AHRS unit tests (until/besides the simulator): a body turning with a
// prescribed rate in an ENU world with the project's field model, exact IMU and magnetometer
// samples plus optional white noise and a constant gyro bias.
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/ahrs/ahrs.hpp"
#include "core/math/rotation.hpp"
#include "core/types/samples.hpp"

namespace sins::ahrs::test {

inline Eigen::Vector3d worldField_uT() {
  const double inc = 60.0 * kDegToRad;
  return 50.0 * Eigen::Vector3d(0.0, std::cos(inc), -std::sin(inc));
}

struct SynthConfig {
  double imu_rate_hz = 200.0;
  double mag_rate_hz = 50.0;
  double duration_s = 10.0;
  Quat q_world_body0 = Quat::Identity();
  std::function<Eigen::Vector3d(double)> omega_body = [](double) {
    return Eigen::Vector3d::Zero().eval();
  };
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double gyro_noise_rad_s = 0.0;  ///< per-sample std
  double acc_noise_m_s2 = 0.0;
  double mag_noise_uT = 0.0;
  /// Extra field in the body frame (a magnet on the device) active in [t0, t1).
  Eigen::Vector3d mag_disturbance_body_uT = Eigen::Vector3d::Zero();
  double disturbance_t0_s = 1e9;
  double disturbance_t1_s = 1e9;
  unsigned seed = 1;
};

struct SynthRecording {
  std::vector<ImuSample> imu;
  std::vector<MagSample> mag;
  std::vector<Quat> truth;  ///< q_world_body at each IMU sample
};

inline SynthRecording synthesize(const SynthConfig& c) {
  SynthRecording r;
  std::mt19937 rng(c.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto noise = [&](double s) { return Eigen::Vector3d(s * n01(rng), s * n01(rng), s * n01(rng)); };
  const double dt = 1.0 / c.imu_rate_hz;
  const int substeps = 10;
  Quat q = c.q_world_body0;
  double next_mag_t = 0.0;
  const int n = static_cast<int>(c.duration_s * c.imu_rate_hz);
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    // A MEMS gyro sample is the rate averaged over the interval that ends at its time stamp
    // (filtered and decimated inside the sensor), as the AHRS assumes.
    Eigen::Vector3d omega_mean = c.omega_body(t);
    if (i > 0) {
      omega_mean.setZero();
      for (int k = 0; k < substeps; ++k) {  // midpoint integration of the exact rate
        const double tm = t - dt + (k + 0.5) * dt / substeps;
        q = (q * quatFromRotationVector(c.omega_body(tm) * dt / substeps)).normalized();
        omega_mean += c.omega_body(tm) / substeps;
      }
    }
    const Eigen::Matrix3d C = q.toRotationMatrix();
    ImuSample s;
    s.t_s = t;
    s.gyro_body_rad_s = omega_mean + c.gyro_bias_rad_s + noise(c.gyro_noise_rad_s);
    s.acc_body_m_s2 =
        C.transpose() * Eigen::Vector3d(0, 0, kStandardGravity_m_s2) + noise(c.acc_noise_m_s2);
    r.imu.push_back(s);
    r.truth.push_back(q);
    if (t + 1e-12 >= next_mag_t) {
      MagSample m;
      m.t_s = t;
      m.mag_sensor_uT = C.transpose() * worldField_uT() + noise(c.mag_noise_uT);
      if (t >= c.disturbance_t0_s && t < c.disturbance_t1_s)
        m.mag_sensor_uT += c.mag_disturbance_body_uT;
      r.mag.push_back(m);
      next_mag_t += 1.0 / c.mag_rate_hz;
    }
  }
  return r;
}

/// Feeds a recording in time order (magnetometer samples first at equal times) and returns one
/// output per IMU sample.
inline std::vector<AhrsOutput> runAhrs(Ahrs& ahrs, const std::vector<ImuSample>& imu,
                                       const std::vector<MagSample>& mag) {
  std::vector<AhrsOutput> out;
  out.reserve(imu.size());
  std::size_t j = 0;
  for (const auto& s : imu) {
    while (j < mag.size() && mag[j].t_s <= s.t_s)
      ahrs.updateMag(mag[j++]);
    out.push_back(ahrs.updateImu(s));
  }
  return out;
}

struct AttitudeErrors {
  double rms_total_deg = 0.0;
  double max_total_deg = 0.0;
  double rms_inclination_deg = 0.0;
  double max_inclination_deg = 0.0;
  double rms_heading_deg = 0.0;
  double max_heading_deg = 0.0;
  int count = 0;
};

/// Errors of q_nav_body against truth for samples with t >= t_from (aligned samples only).
/// Inclination error: angle between true and estimated body-frame "up"; heading error: the yaw
/// angle of the nav-frame error rotation about the navigation up axis.
inline AttitudeErrors attitudeErrors(const std::vector<AhrsOutput>& out,
                                     const std::vector<Quat>& truth_nav_body, double t_from,
                                     const Eigen::Vector3d& up_nav = Eigen::Vector3d::UnitZ()) {
  AttitudeErrors e;
  double s_tot = 0, s_inc = 0, s_head = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!out[i].aligned || out[i].t_s < t_from)
      continue;
    const Quat& qt = truth_nav_body[i];
    const Quat& qe = out[i].q_nav_body;
    const double tot = angleBetween(qt, qe) * kRadToDeg;
    const Eigen::Vector3d up_t = qt.conjugate() * up_nav;
    const Eigen::Vector3d up_e = qe.conjugate() * up_nav;
    const double inc = std::atan2(up_t.cross(up_e).norm(), up_t.dot(up_e)) * kRadToDeg;
    // Heading: rotation about nav up that best maps the true to the estimated attitude.
    const Quat d = qe * qt.conjugate();  // nav-frame error rotation
    const double head = std::abs(2.0 * std::atan2(d.vec().dot(up_nav), d.w())) * kRadToDeg;
    const double head_wrapped = head > 180.0 ? 360.0 - head : head;
    s_tot += tot * tot;
    s_inc += inc * inc;
    s_head += head_wrapped * head_wrapped;
    e.max_total_deg = std::max(e.max_total_deg, tot);
    e.max_inclination_deg = std::max(e.max_inclination_deg, inc);
    e.max_heading_deg = std::max(e.max_heading_deg, head_wrapped);
    ++e.count;
  }
  if (e.count > 0) {
    e.rms_total_deg = std::sqrt(s_tot / e.count);
    e.rms_inclination_deg = std::sqrt(s_inc / e.count);
    e.rms_heading_deg = std::sqrt(s_head / e.count);
  }
  return e;
}

}  // namespace sins::ahrs::test
