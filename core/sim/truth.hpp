#pragma once
// Ground truth of the simulated motion. World (truth) frame is ENU: x east, y north, z up.
// Body frame at rest on a level table: x forward, y left, z up (so the accelerometer reads
// about +1 g on z at rest).
#include <Eigen/Core>

#include "core/math/rotation.hpp"
#include "core/types/samples.hpp"

namespace sins::sim {

/// Gravity in the ENU world frame, m/s^2.
inline Eigen::Vector3d gravityWorld() {
  return {0.0, 0.0, -kStandardGravity_m_s2};
}

/// Earth field in ENU for magnitude B (µT) and inclination I (rad, positive down):
/// B * (0, cos I, -sin I).
inline Eigen::Vector3d earthFieldWorld(double magnitude_uT, double inclination_rad) {
  return magnitude_uT * Eigen::Vector3d(0.0, std::cos(inclination_rad), -std::sin(inclination_rad));
}

/// Truth at one instant. q_world_body is C_b^n (body -> world). omega_body_rad_s is the body
/// angular rate relative to the (non-rotating) world frame, expressed in the body frame.
struct TruthSample {
  double t_s = 0.0;
  Quat q_world_body = Quat::Identity();
  Eigen::Vector3d pos_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_world_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc_world_m_s2 = Eigen::Vector3d::Zero();  ///< kinematic acceleration
  Eigen::Vector3d omega_body_rad_s = Eigen::Vector3d::Zero();
  bool moving = false;  ///< true while translating or rotating

  /// Specific force the accelerometer ideally measures: C_b^n^T (a_world - g_world).
  Eigen::Vector3d specificForceBody() const {
    return q_world_body.conjugate() * (acc_world_m_s2 - gravityWorld());
  }
};

}  // namespace sins::sim
