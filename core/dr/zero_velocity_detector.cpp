#include "core/dr/zero_velocity_detector.hpp"

#include <algorithm>
#include <limits>

namespace sins::dr {

ZeroVelocityDetector::ZeroVelocityDetector(const DetectorParams& params)
    : params_(params),
      window_(std::max(1, params.window_samples)),
      acc_(static_cast<std::size_t>(window_), Eigen::Vector3d::Zero()),
      gyro_(static_cast<std::size_t>(window_), Eigen::Vector3d::Zero()),
      statistic_(std::numeric_limits<double>::quiet_NaN()),
      gravity_m_s2_(params.gravity_m_s2 > 0.0 ? params.gravity_m_s2 : kStandardGravity_m_s2) {}

void ZeroVelocityDetector::reset() {
  next_ = 0;
  count_ = 0;
  statistic_ = std::numeric_limits<double>::quiet_NaN();
  gravity_m_s2_ = params_.gravity_m_s2 > 0.0 ? params_.gravity_m_s2 : kStandardGravity_m_s2;
  gyro_bias_rad_s_.setZero();
}

bool ZeroVelocityDetector::update(const Eigen::Vector3d& acc_body_m_s2,
                                  const Eigen::Vector3d& gyro_body_rad_s) {
  acc_[static_cast<std::size_t>(next_)] = acc_body_m_s2;
  gyro_[static_cast<std::size_t>(next_)] = gyro_body_rad_s - gyro_bias_rad_s_;
  next_ = (next_ + 1) % window_;
  count_ = std::min(count_ + 1, window_);
  if (!windowFull()) {
    return false;
  }
  statistic_ = computeStatistic();
  return statistic_ < params_.threshold;
}

double ZeroVelocityDetector::computeStatistic() const {
  // The window is small (tens of samples): a direct O(W) pass is clearer than running sums and
  // has no cancellation error.
  const double inv_var_a = 1.0 / (params_.sigma_acc_m_s2 * params_.sigma_acc_m_s2);
  const double inv_var_w = 1.0 / (params_.sigma_gyro_rad_s * params_.sigma_gyro_rad_s);
  const double g = gravity_m_s2_;
  Eigen::Vector3d mean_acc = Eigen::Vector3d::Zero();
  for (const auto& a : acc_) {
    mean_acc += a;
  }
  mean_acc /= window_;
  double sum = 0.0;
  switch (params_.type) {
    case DetectorType::kAccMovingVariance:
      for (const auto& a : acc_) {
        sum += (a - mean_acc).squaredNorm() * inv_var_a;
      }
      break;
    case DetectorType::kAccMagnitude:
      for (const auto& a : acc_) {
        const double d = a.norm() - g;
        sum += d * d * inv_var_a;
      }
      break;
    case DetectorType::kAngularRateEnergy:
      for (const auto& w : gyro_) {
        sum += w.squaredNorm() * inv_var_w;
      }
      break;
    case DetectorType::kGlrtShoe: {
      const double n = mean_acc.norm();
      const Eigen::Vector3d gravity_dir =
          n > 0.0 ? Eigen::Vector3d(mean_acc / n) : Eigen::Vector3d::UnitZ();
      for (std::size_t k = 0; k < acc_.size(); ++k) {
        sum += (acc_[k] - g * gravity_dir).squaredNorm() * inv_var_a +
               gyro_[k].squaredNorm() * inv_var_w;
      }
      break;
    }
  }
  return sum / window_;
}

}  // namespace sins::dr
