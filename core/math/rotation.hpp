#pragma once
// Rotation conventions used everywhere in SINS Studio:
//  - quaternions are Hamilton, written scalar first [w x y z] when stored as a vector;
//  - q_nav_body rotates body-frame vectors into the navigation frame: v_nav = C_nav_body * v_body,
//    with C_nav_body = C_b^n = dcmFromQuat(q_nav_body);
//  - Euler angles are the aerospace Z-Y-X sequence (yaw psi, pitch theta, roll phi), radians:
//    C_b^n = Rz(yaw) * Ry(pitch) * Rx(roll).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sins {

using Quat = Eigen::Quaterniond;

/// Euler angles of the Z-Y-X sequence, radians.
struct EulerZyx {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
};

/// [w x y z] vector from a quaternion.
Eigen::Vector4d quatToWxyz(const Quat& q);
/// Quaternion from a [w x y z] vector (not normalised).
Quat quatFromWxyz(const Eigen::Vector4d& wxyz);

/// Direction cosine matrix C_b^n of q_nav_body.
Eigen::Matrix3d dcmFromQuat(const Quat& q_nav_body);
/// Unit quaternion of a rotation matrix; the result has w >= 0.
Quat quatFromDcm(const Eigen::Matrix3d& C_nav_body);

EulerZyx eulerFromDcm(const Eigen::Matrix3d& C_nav_body);
Eigen::Matrix3d dcmFromEuler(const EulerZyx& euler);

/// Skew-symmetric (cross-product) matrix: skew(a) * b == a.cross(b).
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// 4x4 matrix Omega(w) with d/dt [w x y z] = 0.5 * Omega(omega_body) * [w x y z]
/// for q_nav_body and the body angular rate omega_body (rad/s).
Eigen::Matrix4d omegaMatrix(const Eigen::Vector3d& omega_body_rad_s);

/// Rotation vector (axis * angle, rad) to quaternion, exact for any angle.
Quat quatFromRotationVector(const Eigen::Vector3d& rotvec_rad);
/// Quaternion to rotation vector (axis * angle), angle in [0, pi].
Eigen::Vector3d rotationVectorFromQuat(const Quat& q);

/// Smallest angle (rad, in [0, pi]) of the rotation that takes a to b.
double angleBetween(const Quat& a, const Quat& b);

}  // namespace sins
