#include "core/ahrs/alignment.hpp"

#include <cmath>

namespace sins::ahrs {

namespace {

Eigen::Vector3d acRms(const Eigen::Vector3d& sum, const Eigen::Vector3d& sum_sq, int n) {
  if (n < 2)
    return Eigen::Vector3d::Zero();
  const Eigen::Vector3d mean = sum / n;
  return (sum_sq / n - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
}

}  // namespace

void AlignmentWindow::addImu(double t_s, const Eigen::Vector3d& gyro, const Eigen::Vector3d& acc) {
  if (!started) {
    started = true;
    t_start_s = t_s;
  }
  t_last_s = t_s;
  ++n_imu;
  sum_gyro += gyro;
  sum_gyro_sq += gyro.cwiseProduct(gyro);
  sum_acc += acc;
  sum_acc_sq += acc.cwiseProduct(acc);
}

void AlignmentWindow::addMag(const Eigen::Vector3d& mag) {
  ++n_mag;
  sum_mag += mag;
}

Eigen::Vector3d AlignmentWindow::gyroAcRms() const {
  return acRms(sum_gyro, sum_gyro_sq, n_imu);
}

Eigen::Vector3d AlignmentWindow::accAcRms() const {
  return acRms(sum_acc, sum_acc_sq, n_imu);
}

bool AlignmentWindow::isStatic(const AhrsParams& p) const {
  if (n_imu < 2)
    return false;
  return gyroAcRms().norm() < p.rest_gyro_threshold_rad_s &&
         meanGyro().norm() < p.rest_gyro_threshold_rad_s &&
         accAcRms().norm() < p.rest_acc_threshold_m_s2;
}

}  // namespace sins::ahrs
