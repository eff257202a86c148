#pragma once
// Quality metrics of a magnetometer calibration over a subset of points (internal to calib).
#include <cstdint>
#include <span>

#include "core/calib/mag_calibration.hpp"

namespace sins::calib {

/// Metrics over the points whose keep flag is nonzero (empty keep = all points); raw_field and
/// sample_count always cover every point. condition_number and hard_iron_sigma_uT are left 0.
MagCalibrationMetrics evaluateMagCalibrationOn(const MagCalibration& calibration,
                                               std::span<const Eigen::Vector3d> points_uT,
                                               std::span<const std::uint8_t> keep,
                                               std::span<const Eigen::Vector3d> acc_sensor);

/// Mean, standard deviation (population) and range of values; zeros for an empty input.
FieldStats fieldStats(std::span<const double> values);

}  // namespace sins::calib
