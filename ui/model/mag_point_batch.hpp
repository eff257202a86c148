#pragma once
// Magnetometer points and calibration progress as the calibration wizard sees them. The worker
// fills these from core/calib; the wizard only displays them.
#include <array>
#include <string>
#include <vector>

#include <QMetaType>

namespace sins::ui {

/// Raw magnetometer points in the sensor frame, appended to the point cloud.
struct MagPointBatch {
  std::vector<std::array<float, 3>> mag_sensor_uT;  ///< one entry per point
  std::vector<double> t_s;                          ///< same length, seconds
  std::vector<int> cell;       ///< coverage cell index (0..cells-1) per point, -1 unknown
  std::vector<bool> excluded;  ///< true for points dropped as a disturbance (same length)
};

/// Live coverage model of the calibration engine (equal-area cells in the sensor frame).
struct CoverageState {
  std::vector<std::array<float, 3>> cell_centres;  ///< unit vectors, one per cell
  std::vector<float> cell_fill;                    ///< 0 (empty) .. 1 (enough points), one per cell
  float coverage_fraction = 0.0f;                  ///< share of cells filled, 0..1
  int point_count = 0;                             ///< accepted points so far
  bool has_next_direction = false;
  std::array<float, 3> next_direction_sensor{0.0f, 0.0f, 1.0f};  ///< unit, "point here next"
  std::string next_sentence;  ///< e.g. "Turn the board so that +Z points down."
  bool disturbance = false;   ///< the field magnitude jumped; recent points excluded
};

/// Live fit quality during capture and the final result card.
struct CalibrationCheck {
  std::string name;   ///< e.g. "Coverage"
  std::string value;  ///< formatted with its unit, e.g. "87 %"
  std::string limit;  ///< e.g. ">= 80 %"
  bool pass = false;
  std::string reason;  ///< in words, e.g. "directions around -Y were never visited"
};

struct EllipsoidFit {
  bool valid = false;
  std::array<float, 3> centre_uT{0.0f, 0.0f, 0.0f};  ///< hard-iron offset
  /// Row-major 3x3 matrix mapping the unit sphere onto the raw-data ellipsoid (raw = c + M u).
  std::array<float, 9> shape{1, 0, 0, 0, 1, 0, 0, 0, 1};
  float field_uT = 50.0f;  ///< radius the calibrated data is scaled to
};

struct CalibrationResultCard {
  bool accepted = false;
  std::string summary;  ///< one sentence: why it passed or failed
  std::vector<CalibrationCheck> checks;
  EllipsoidFit fit;
  std::vector<std::array<float, 3>> calibrated_uT;  ///< the captured points after calibration
  std::vector<double> t_s;                          ///< time of each captured point
  std::vector<float> magnitude_raw_uT;              ///< |m| before, per point
  std::vector<float> magnitude_calibrated_uT;       ///< |m| after, per point
};

/// The hold-still step: what the engine found while the board lay still.
struct StillnessResult {
  bool still = false;
  double duration_s = 0.0;
  std::array<double, 3> gyro_bias_body_rad_s{0.0, 0.0, 0.0};
  double acc_norm_m_s2 = 0.0;     ///< expected close to 9.80665
  double gyro_noise_rad_s = 0.0;  ///< standard deviation
  double acc_noise_m_s2 = 0.0;
  double mag_noise_uT = 0.0;
  std::string message;  ///< e.g. "The board moved during the hold; lay it flat and retry."
};

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::MagPointBatch)
Q_DECLARE_METATYPE(sins::ui::CoverageState)
Q_DECLARE_METATYPE(sins::ui::CalibrationResultCard)
Q_DECLARE_METATYPE(sins::ui::StillnessResult)
