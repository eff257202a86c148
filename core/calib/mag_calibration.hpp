#pragma once
// Magnetometer hard/soft-iron calibration (the seed article's ellipsoid fit, done properly).
//
// Model:  m_cal = W (m_raw - b),  W symmetric positive definite (soft iron, dimensionless),
//         b the hard-iron offset (uT), |m_cal| = field_uT on the fitted ellipsoid.
//
// Usage:  MagCalibrationResult r = calibrateMagnetometer(points_uT, params);
//         if (r.ok) m_cal = r.calibration.apply(m_raw);
// All inputs and outputs are in the magnetometer's sensor frame, axis order X, Y, Z, microtesla.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/calib/sphere_cells.hpp"

namespace sins::calib {

/// Which quadric is fitted (MotionCal's ladder of 4, 7 and 10 parameters).
enum class MagModel {
  kAuto,        ///< chosen from point count and sphere coverage (reason reported)
  kOffsetOnly,  ///< sphere: hard iron + radius (4 parameters), W = I
  kDiagonal,    ///< axis-aligned ellipsoid: hard iron + 3 scales (7 parameters)
  kFull,        ///< general ellipsoid: hard iron + symmetric W (10 parameters)
};

/// "auto", "offset", "diagonal", "full".
const char* magModelName(MagModel model);
/// Inverse of magModelName; false for an unknown name.
bool magModelFromName(const std::string& name, MagModel* model);

struct MagCalibrationParams {
  MagModel model = MagModel::kAuto;

  /// Known local field strength (uT, e.g. from the WMM); 0 = use the fitted ellipsoid's
  /// geometric-mean radius, which makes det(W) = 1.
  double reference_field_uT = 0.0;

  // Automatic model choice (kAuto). Coverage is the % of the 100 equal-area cells holding at
  // least one point, seen from a first sphere fit's centre.
  std::size_t min_points_full = 100;          ///< points needed for the 10-parameter fit
  double min_coverage_full_percent = 50;      ///< % of cells needed for the 10-parameter fit
  std::size_t min_points_diagonal = 40;       ///< points needed for the 7-parameter fit
  double min_coverage_diagonal_percent = 25;  ///< % of cells needed for the 7-parameter fit

  // Iterative outlier rejection on the radial residual |m_cal| - median.
  double outlier_threshold_sigma = 4.0;  ///< reject beyond this many robust sigmas (1.4826 MAD)
  int outlier_iterations = 3;            ///< refits after rejection; 0 disables rejection
  double max_outlier_fraction = 0.25;    ///< more outliers than this is an error (disturbed data)

  // Acceptance thresholds (defaults modelled on MotionCal), all in percent except the field.
  double max_gaps_percent = 15.0;      ///< % of the 100 cells without any point
  double max_variance_percent = 4.5;   ///< std/mean of |m_cal|
  double max_wobble_percent = 4.0;     ///< |mean of cell-averaged m_cal| / field
  double max_fit_error_percent = 5.0;  ///< RMS of |m_cal| - field, relative to field
  double min_field_uT = 22.0;          ///< weakest plausible Earth field (uT)
  double max_field_uT = 67.0;          ///< strongest plausible Earth field (uT)
};

/// The calibration itself: what firmware and the estimators need.
struct MagCalibration {
  Eigen::Matrix3d soft_iron_W = Eigen::Matrix3d::Identity();  ///< symmetric positive definite
  Eigen::Vector3d hard_iron_uT = Eigen::Vector3d::Zero();     ///< ellipsoid centre b, uT
  double field_uT = 0.0;                                      ///< calibrated field strength, uT
  MagModel model = MagModel::kFull;                           ///< model that produced it
  /// The board: magnetometer axes into the IMU body frame, a signed permutation (how the chip
  /// is mounted; axis_map.hpp), then the small fixed rotation between the two chips (measured
  /// from still poses: mag_alignment.hpp). Identity: the sensor frame is the body frame.
  Eigen::Matrix3d axis_map_body_sensor = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d alignment_body = Eigen::Matrix3d::Identity();

  /// Calibrated field in the magnetometer's own axes: W (m_raw - b), uT.
  Eigen::Vector3d applyInSensorFrame(const Eigen::Vector3d& m_raw_uT) const {
    return soft_iron_W * (m_raw_uT - hard_iron_uT);
  }
  /// Calibrated field in the IMU body frame: alignment * axis_map * W (m_raw - b), uT. This is
  /// where the board description reaches every consumer of raw samples.
  Eigen::Vector3d apply(const Eigen::Vector3d& m_raw_uT) const {
    return alignment_body * (axis_map_body_sensor * applyInSensorFrame(m_raw_uT));
  }
};

/// Mean, standard deviation and range of field magnitudes (uT).
struct FieldStats {
  double mean_uT = 0.0;
  double std_uT = 0.0;
  double min_uT = 0.0;
  double max_uT = 0.0;
};

constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

struct MagCalibrationMetrics {
  std::size_t sample_count = 0;     ///< points given
  std::size_t inlier_count = 0;     ///< points used by the final fit
  std::size_t outlier_count = 0;    ///< all points not used (screened + residual outliers)
  std::size_t nonfinite_count = 0;  ///< screened out before the fit: NaN or infinite
  std::size_t far_count = 0;        ///< screened out before the fit: far outside the field
  double field_uT = 0.0;            ///< fitted (or reference) field strength
  double fit_error_uT = 0.0;        ///< RMS of |m_cal| - field over inliers, uT
  double fit_error_percent = 0.0;   ///< the same relative to the field, %
  double variance_percent = 0.0;    ///< std/mean of |m_cal| over inliers, %
  double gaps_percent = 0.0;        ///< % of the 100 cells (calibrated directions) without a point
  double wobble_percent = 0.0;      ///< |mean of per-cell mean m_cal| / field, %
  FieldStats raw_field;             ///< |m_raw| of the points that passed screening
  FieldStats calibrated_field;      ///< |m_cal| of the inliers (after calibration)
  double condition_number = 0.0;    ///< of the conditioned normal matrix of the final fit
  Eigen::Vector3d hard_iron_sigma_uT = Eigen::Vector3d::Zero();  ///< 1-sigma of b per axis
  double dip_angle_mean_deg = kNotAvailable;                     ///< with accelerometer data only
  double dip_angle_std_deg = kNotAvailable;  ///< spread of the dip angle, with accel only
  CellCounts cell_counts{};                  ///< inliers per cell (calibrated directions)
  /// The measurement behind calibration.alignment_body (mag_board.hpp); NaN: not measured.
  double alignment_residual_deg = kNotAvailable;  ///< RMS gravity-field angle residual
  Eigen::Vector3d alignment_sigma_deg = Eigen::Vector3d::Constant(kNotAvailable);  ///< about x y z
};

/// Verdict of the acceptance rule; failed_checks says what failed and why, in plain words.
struct MagAcceptance {
  bool accepted = false;
  std::vector<std::string> failed_checks;
};

struct MagCalibrationResult {
  bool ok = false;
  std::string error;  ///< why the fit failed (empty when ok)
  MagCalibration calibration;
  MagCalibrationMetrics metrics;
  MagAcceptance acceptance;
  std::string model_reason;  ///< why this model was used
  /// The points rejected before the fit, in words ("3 samples far outside the field (...),
  /// rejected"); empty when none were. The counts are in metrics.
  std::string screening;
};

/// Fits a calibration to raw magnetometer points (uT, sensor frame). Points that cannot be
/// measurements (non-finite, far outside the field: mag_screening.hpp) are rejected first, then
/// the model is chosen and fitted, then residual outliers are rejected. Optional accelerometer
/// specific force (any unit, same length as points, taken at the same instants) adds the
/// dip-angle metrics. Never throws for bad input: ok = false with the reason in error.
MagCalibrationResult calibrateMagnetometer(std::span<const Eigen::Vector3d> points_uT,
                                           const MagCalibrationParams& params = {},
                                           std::span<const Eigen::Vector3d> acc_sensor = {});

/// Metrics of a calibration applied to points (all points are treated as inliers).
MagCalibrationMetrics evaluateMagCalibration(const MagCalibration& calibration,
                                             std::span<const Eigen::Vector3d> points_uT,
                                             std::span<const Eigen::Vector3d> acc_sensor = {});

/// The acceptance rule: every threshold in params checked against metrics.
MagAcceptance judgeMagCalibration(const MagCalibrationMetrics& metrics,
                                  const MagCalibrationParams& params);

}  // namespace sins::calib
