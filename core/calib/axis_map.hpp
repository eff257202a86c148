#pragma once
// Signed axis permutations: how a sensor chip is mounted relative to the IMU body frame.
//
// Text form: three signed sensor axes, one per body axis, e.g. "+y,-x,+z" means
// body x = +sensor y, body y = -sensor x, body z = +sensor z. The matrix form P maps sensor
// coordinates into body coordinates (v_body = P v_sensor); each row holds one +-1.
#include <Eigen/Core>
#include <optional>
#include <string>

namespace sins::calib {

/// P from its text form; nullopt (and the reason in *error) for anything else, including a
/// mirror image (det P = -1: no mounting of a right-handed chip).
std::optional<Eigen::Matrix3d> parseAxisMap(const std::string& text, std::string* error);

/// "+x,+y,+z" for the identity; P must be a signed permutation.
std::string axisMapText(const Eigen::Matrix3d& P);

/// True when every row and column of P holds exactly one +-1 and zeros elsewhere.
bool isSignedPermutation(const Eigen::Matrix3d& P);

/// The signed permutation closest to a rotation or reflection R (largest |R_ij| per row);
/// nullopt when R is too far from any (two rows pick the same column).
std::optional<Eigen::Matrix3d> nearestSignedPermutation(const Eigen::Matrix3d& R);

}  // namespace sins::calib
