#include "core/dr/zero_velocity_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sins::dr {

void StillRunNoise::add(const Eigen::Vector3d& acc_body_m_s2,
                        const Eigen::Vector3d& gyro_body_rad_s) {
  if (count_ == 0) {
    acc_sum_sq_.setZero();
    gyro_sum_sq_.setZero();
  } else {
    acc_sum_sq_ += (acc_body_m_s2 - acc_prev_).cwiseAbs2();
    gyro_sum_sq_ += (gyro_body_rad_s - gyro_prev_).cwiseAbs2();
  }
  acc_prev_ = acc_body_m_s2;
  gyro_prev_ = gyro_body_rad_s;
  ++count_;
}

double StillRunNoise::sigma(const Eigen::Vector3d& diff_sum_sq) const {
  if (count_ < 2) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Var(x_k - x_{k-1}) = 2 sigma^2 for white noise.
  const Eigen::Vector3d var = diff_sum_sq / (2.0 * (count_ - 1));
  return std::sqrt(var.mean());
}

ZeroVelocityDetector::ZeroVelocityDetector(const DetectorParams& params)
    : params_(params),
      window_(std::max(1, params.window_samples)),
      acc_(static_cast<std::size_t>(window_), Eigen::Vector3d::Zero()),
      gyro_(static_cast<std::size_t>(window_), Eigen::Vector3d::Zero()),
      statistic_(std::numeric_limits<double>::quiet_NaN()),
      gravity_m_s2_(params.gravity_m_s2 > 0.0 ? params.gravity_m_s2 : kStandardGravity_m_s2),
      sigma_acc_m_s2_(params.sigma_acc_m_s2),
      sigma_gyro_rad_s_(params.sigma_gyro_rad_s) {}

void ZeroVelocityDetector::reset() {
  next_ = 0;
  count_ = 0;
  statistic_ = std::numeric_limits<double>::quiet_NaN();
  gravity_m_s2_ = params_.gravity_m_s2 > 0.0 ? params_.gravity_m_s2 : kStandardGravity_m_s2;
  gyro_bias_rad_s_.setZero();
  sigma_acc_m_s2_ = params_.sigma_acc_m_s2;
  sigma_gyro_rad_s_ = params_.sigma_gyro_rad_s;
  still_run_.clear();
  noise_measurements_ = 0;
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
  statistic_ = computeStatistic(params_.type);
  const bool stationary = statistic_ < params_.threshold;
  measureNoise(stationary, acc_body_m_s2, gyro_body_rad_s);
  return stationary;
}

void ZeroVelocityDetector::measureNoise(bool stationary, const Eigen::Vector3d& acc,
                                        const Eigen::Vector3d& gyro) {
  const bool wanted = params_.noise_source == NoiseSource::kFirstStillWindow &&
                      (noise_measurements_ == 0 || params_.adaptive_noise);
  if (!wanted || !stationary) {
    still_run_.clear();
    return;
  }
  still_run_.add(acc, gyro);
  if (still_run_.count() < std::max(2, params_.noise_window_samples)) {
    return;
  }
  const double sa = still_run_.accSigma();
  const double sw = still_run_.gyroSigma();
  still_run_.clear();  // the next measurement (adaptive) starts a new run
  if (!(sa > 0.0) || !(sw > 0.0)) {
    return;  // a quantised or stuck sensor: keep the given values
  }
  const double w = noise_measurements_ == 0 ? 1.0 : params_.noise_adapt_weight;
  sigma_acc_m_s2_ += w * (sa - sigma_acc_m_s2_);
  sigma_gyro_rad_s_ += w * (sw - sigma_gyro_rad_s_);
  ++noise_measurements_;
}

double ZeroVelocityDetector::angularRateEnergy() const {
  return windowFull() ? computeStatistic(DetectorType::kAngularRateEnergy)
                      : std::numeric_limits<double>::quiet_NaN();
}

double ZeroVelocityDetector::mbgtdDistance() const {
  // Samples in time order, their distance matrix and its 2-D prefix sums, so the mean distance
  // between the blocks [0, i] and [j, W-1] is one lookup: O(W^2) instead of O(W^4).
  const int n = window_;
  std::vector<Eigen::Vector3d>& a = ordered_acc_;
  a.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    a[static_cast<std::size_t>(k)] = acc_[static_cast<std::size_t>((next_ + k) % n)];
  }
  // prefix[r * (n + 1) + c] = sum of d(p, q) for p < r, q < c (row and column 0 stay 0).
  std::vector<double>& prefix = distance_prefix_;
  prefix.assign(static_cast<std::size_t>((n + 1) * (n + 1)), 0.0);
  const auto at = [&](int r, int c) -> double& {
    return prefix[static_cast<std::size_t>(r * (n + 1) + c)];
  };
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double d = (a[static_cast<std::size_t>(r)] - a[static_cast<std::size_t>(c)]).norm();
      at(r + 1, c + 1) = d + at(r, c + 1) + at(r + 1, c) - at(r, c);
    }
  }
  double best = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      // rows p in [0, i], columns q in [j, n-1]
      const double block = at(i + 1, n) - at(i + 1, j);
      best = std::max(best, block / ((i + 1.0) * (n - j)));
    }
  }
  return best;
}

double ZeroVelocityDetector::computeStatistic(DetectorType type) const {
  // The window is small (tens of samples): a direct O(W) pass is clearer than running sums and
  // has no cancellation error.
  const double inv_var_a = 1.0 / (sigma_acc_m_s2_ * sigma_acc_m_s2_);
  const double inv_var_w = 1.0 / (sigma_gyro_rad_s_ * sigma_gyro_rad_s_);
  const double g = gravity_m_s2_;
  Eigen::Vector3d mean_acc = Eigen::Vector3d::Zero();
  for (const auto& a : acc_) {
    mean_acc += a;
  }
  mean_acc /= window_;
  double sum = 0.0;
  switch (type) {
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
    case DetectorType::kMbgtd: {
      const double d = mbgtdDistance();
      return d * d * inv_var_a;
    }
  }
  return sum / window_;
}

}  // namespace sins::dr
