#pragma once
// Step 1 of the calibration wizard: how to capture.
#include <QMetaType>

#include <Eigen/Core>

namespace sins::ui {

struct CalibrationCaptureSettings {
  int rm3100_cycle_count = 200;    ///< RM3100 cycle count (50..400): resolution vs rate
  double expected_field_uT = 0.0;  ///< local field magnitude if known (0 = unknown)
  double hold_still_s = 3.0;       ///< length of the hold-still step
  /// The board description: magnetometer axes into the IMU body frame (core/calib/axis_map.hpp),
  /// checked and completed by the alignment the final fit measures (core/calib/mag_board.hpp).
  Eigen::Matrix3d axis_map_body_sensor = Eigen::Matrix3d::Identity();
  bool operator==(const CalibrationCaptureSettings&) const = default;
};

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::CalibrationCaptureSettings)
