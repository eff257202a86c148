#include "core/calib/mag_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/types/samples.hpp"

namespace sins::calib {
namespace {

std::string describe(const char* fmt, double a, double b) {
  char buf[320];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

}  // namespace

FieldStats fieldStats(std::span<const double> values) {
  FieldStats s;
  if (values.empty()) {
    return s;
  }
  double sum = 0.0;
  s.min_uT = values[0];
  s.max_uT = values[0];
  for (double v : values) {
    sum += v;
    s.min_uT = std::min(s.min_uT, v);
    s.max_uT = std::max(s.max_uT, v);
  }
  s.mean_uT = sum / static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) {
    ss += (v - s.mean_uT) * (v - s.mean_uT);
  }
  s.std_uT = std::sqrt(ss / static_cast<double>(values.size()));
  return s;
}

MagCalibrationMetrics evaluateMagCalibrationOn(const MagCalibration& calibration,
                                               std::span<const Eigen::Vector3d> points_uT,
                                               std::span<const std::uint8_t> keep,
                                               std::span<const Eigen::Vector3d> acc_sensor) {
  MagCalibrationMetrics m;
  m.sample_count = points_uT.size();
  m.field_uT = calibration.field_uT;
  const bool with_acc = acc_sensor.size() == points_uT.size();

  std::vector<double> raw_norms;
  std::vector<double> cal_norms;
  std::vector<double> dips_deg;
  raw_norms.reserve(points_uT.size());
  cal_norms.reserve(points_uT.size());
  std::array<Eigen::Vector3d, kSphereCellCount> cell_sums;
  cell_sums.fill(Eigen::Vector3d::Zero());
  double sq_err = 0.0;
  for (std::size_t i = 0; i < points_uT.size(); ++i) {
    raw_norms.push_back(points_uT[i].norm());
    if (!keep.empty() && !keep[i]) {
      continue;
    }
    const Eigen::Vector3d m_cal = calibration.apply(points_uT[i]);
    const double r = m_cal.norm();
    cal_norms.push_back(r);
    sq_err += (r - calibration.field_uT) * (r - calibration.field_uT);
    const int cell = sphereCellIndex(m_cal);
    if (cell >= 0) {
      ++m.cell_counts[static_cast<std::size_t>(cell)];
      cell_sums[static_cast<std::size_t>(cell)] += m_cal;
    }
    if (with_acc) {
      const double a = acc_sensor[i].norm();
      if (a > 0.0 && r > 0.0 && std::isfinite(a)) {
        // Specific force at rest points up, so down = -acc; dip = elevation of m below horizon.
        const double s = std::clamp(-m_cal.dot(acc_sensor[i]) / (a * r), -1.0, 1.0);
        dips_deg.push_back(std::asin(s) * kRadToDeg);
      }
    }
  }
  m.inlier_count = cal_norms.size();
  m.outlier_count = m.sample_count - m.inlier_count;
  m.raw_field = fieldStats(raw_norms);
  m.calibrated_field = fieldStats(cal_norms);
  if (m.inlier_count > 0 && calibration.field_uT > 0.0) {
    m.fit_error_uT = std::sqrt(sq_err / static_cast<double>(m.inlier_count));
    m.fit_error_percent = 100.0 * m.fit_error_uT / calibration.field_uT;
  }
  if (m.calibrated_field.mean_uT > 0.0) {
    m.variance_percent = 100.0 * m.calibrated_field.std_uT / m.calibrated_field.mean_uT;
  }
  int covered = 0;
  Eigen::Vector3d sum_of_cell_means = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < cell_sums.size(); ++c) {
    if (m.cell_counts[c] > 0) {
      ++covered;
      sum_of_cell_means += cell_sums[c] / m.cell_counts[c];
    }
  }
  m.gaps_percent = 100.0 * (kSphereCellCount - covered) / kSphereCellCount;
  if (covered > 0 && calibration.field_uT > 0.0) {
    m.wobble_percent = 100.0 * (sum_of_cell_means / covered).norm() / calibration.field_uT;
  }
  if (!dips_deg.empty()) {
    const FieldStats d = fieldStats(dips_deg);
    m.dip_angle_mean_deg = d.mean_uT;
    m.dip_angle_std_deg = d.std_uT;
  }
  return m;
}

MagCalibrationMetrics evaluateMagCalibration(const MagCalibration& calibration,
                                             std::span<const Eigen::Vector3d> points_uT,
                                             std::span<const Eigen::Vector3d> acc_sensor) {
  return evaluateMagCalibrationOn(calibration, points_uT, {}, acc_sensor);
}

MagAcceptance judgeMagCalibration(const MagCalibrationMetrics& m, const MagCalibrationParams& p) {
  MagAcceptance a;
  if (!(m.gaps_percent < p.max_gaps_percent)) {
    a.failed_checks.push_back(describe(
        "coverage: %.1f %% of the sphere of orientations has no samples (limit %.1f %%); turn "
        "the board through the orientations the coverage view shows as empty",
        m.gaps_percent, p.max_gaps_percent));
  }
  if (!(m.variance_percent < p.max_variance_percent)) {
    a.failed_checks.push_back(
        describe("variance: the calibrated field strength varies by %.2f %% (limit %.2f %%); keep "
                 "magnets, motors and steel away and record again",
                 m.variance_percent, p.max_variance_percent));
  }
  if (!(m.wobble_percent < p.max_wobble_percent)) {
    a.failed_checks.push_back(describe(
        "wobble: the calibrated sphere is off-centre by %.2f %% of its radius (limit %.2f %%); "
        "the orientations were covered unevenly, fill the gaps",
        m.wobble_percent, p.max_wobble_percent));
  }
  if (!(m.fit_error_percent < p.max_fit_error_percent)) {
    a.failed_checks.push_back(
        describe("fit error: the points deviate from the fitted ellipsoid by %.2f %% RMS (limit "
                 "%.2f %%); the data were disturbed or the sensor moved near iron",
                 m.fit_error_percent, p.max_fit_error_percent));
  }
  if (!(m.field_uT >= p.min_field_uT && m.field_uT <= p.max_field_uT)) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "field strength: %.1f uT is outside the Earth's range %.0f-%.0f uT; check the "
                  "sensor scale (cycle count) or a nearby magnet",
                  m.field_uT, p.min_field_uT, p.max_field_uT);
    a.failed_checks.emplace_back(buf);
  }
  a.accepted = a.failed_checks.empty();
  return a;
}

}  // namespace sins::calib
