#pragma once
// The board description step of a magnetometer calibration, the same for
// `sins-studio --headless calibrate` and the GUI wizard: the user's axis map (how the chip is
// wired into the IMU body frame, axis_map.hpp) goes into the calibration, and when every point
// has an accelerometer sample the capture's still poses check it and measure the small mounting
// rotation (mag_alignment.hpp).
#include <Eigen/Core>
#include <span>
#include <string>

#include "core/calib/mag_alignment.hpp"
#include "core/calib/mag_calibration.hpp"

namespace sins::calib {

struct MagBoardCheck {
  bool measured = false;         ///< the alignment could be measured (enough still poses)
  MagAlignmentResult alignment;  ///< the measurement (when measured)
  /// One line for people: "alignment: axis map +x,+y,+z fits; ..." or "alignment not measured:
  /// ..."; empty when there were no accelerometer samples.
  std::string note;
};

/// Sets r->calibration.axis_map_body_sensor = axis_map. With one accelerometer sample (body
/// frame) per raw point and an accepted calibration: a fitting map gets the measured alignment
/// (calibration.alignment_body, metrics.alignment_*); a wrong one fails the acceptance with a check
/// that names the wiring found ("axis map: ... wired as +y,-x,+z: set that axis map"). r must be
/// ok.
MagBoardCheck describeBoard(std::span<const Eigen::Vector3d> mag_raw_uT,
                            std::span<const Eigen::Vector3d> acc_body_m_s2,
                            const Eigen::Matrix3d& axis_map_body_sensor, MagCalibrationResult* r,
                            const MagAlignmentParams& params = {});

}  // namespace sins::calib
