#pragma once
// Baseline-shift estimate of the navigation-frame acceleration (article: "Baseline Shifting
// Cancellation", the green trace of its Fig. 11), updated only from zero-velocity samples, where
// the true acceleration is zero and a_n is all baseline.
#include <Eigen/Core>

#include "core/dr/dead_reckoning_params.hpp"

namespace sins::dr {

struct BaselineState {
  /// kNavOffset: the offset (x.head<3>() unused, x.tail<3>() = offset).
  /// kBodyBias: x = [body bias b (m/s^2); nav offset d (m/s^2)].
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();  ///< kBodyBias covariance
  /// Attitude while a_n0 was averaged (zero if a_n0 carries no bias).
  Eigen::Matrix3d C_ref_nav_body = Eigen::Matrix3d::Zero();
  std::uint64_t updates = 0;  ///< zero-velocity samples absorbed
};

/// Fresh state (covariance from the params).
BaselineState makeBaselineState(const DeadReckoningParams& params);
/// Time update over dt (kBodyBias: the random walks grow the covariance).
void predictBaseline(BaselineState& state, const DeadReckoningParams& params, double dt_s);
/// One zero-velocity sample: attitude and raw a_n (eq. 14) at that time.
void updateBaseline(BaselineState& state, const DeadReckoningParams& params, double dt_s,
                    const Eigen::Matrix3d& C_nav_body, const Eigen::Vector3d& acc_nav_raw_m_s2);
/// The baseline of a_n at attitude C_nav_body, m/s^2.
Eigen::Vector3d baselineNav(const BaselineState& state, const DeadReckoningParams& params,
                            const Eigen::Matrix3d& C_nav_body);

}  // namespace sins::dr
