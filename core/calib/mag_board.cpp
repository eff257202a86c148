#include "core/calib/mag_board.hpp"

#include <vector>

namespace sins::calib {

MagBoardCheck describeBoard(std::span<const Eigen::Vector3d> mag_raw_uT,
                            std::span<const Eigen::Vector3d> acc_body_m_s2,
                            const Eigen::Matrix3d& axis_map_body_sensor, MagCalibrationResult* r,
                            const MagAlignmentParams& params) {
  MagBoardCheck check;
  r->calibration.axis_map_body_sensor = axis_map_body_sensor;
  if (!r->ok || acc_body_m_s2.empty() || acc_body_m_s2.size() != mag_raw_uT.size()) {
    return check;
  }
  // The angles come from the calibrated field: a rejected calibration would be fitted instead.
  if (!r->acceptance.accepted) {
    check.note =
        "alignment not measured: the calibration was rejected, and the alignment is "
        "measured on the calibrated field";
    return check;
  }
  std::vector<Eigen::Vector3d> m_sensor;
  m_sensor.reserve(mag_raw_uT.size());
  for (const auto& m : mag_raw_uT) {
    m_sensor.push_back(r->calibration.applyInSensorFrame(m));
  }
  check.alignment = estimateMagAlignment(m_sensor, acc_body_m_s2, axis_map_body_sensor, params);
  const MagAlignmentResult& a = check.alignment;
  if (!a.ok) {
    check.note = "alignment not measured: " + a.error;
    return check;
  }
  check.measured = true;
  check.note = "alignment: " + a.message;
  if (!a.given_map_fits) {
    r->acceptance.failed_checks.push_back("axis map: " + a.message);
    r->acceptance.accepted = false;
    return check;
  }
  // A map that fits but is not the nearest permutation (a weak capture) keeps no alignment:
  // the rotation measured belongs to the other wiring.
  if (a.axis_map_body_sensor == axis_map_body_sensor) {
    r->calibration.alignment_body = a.alignment_body;
    r->metrics.alignment_residual_deg = a.residual_deg;
    r->metrics.alignment_sigma_deg = a.alignment_sigma_deg;
  }
  return check;
}

}  // namespace sins::calib
