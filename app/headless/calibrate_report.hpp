#pragma once
// The calibration step shared by `calibrate` and `demo`: fit, write the files, print the report.
#include <QString>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/calib/mag_calibration.hpp"

namespace sins::headless {

struct CalibrationOutputs {
  QString json;      ///< required
  QString c_header;  ///< empty: not written
  QString ini;       ///< empty: not written
};

/// Human-readable metrics and verdict (several lines, each ending in '\n').
std::string calibrationReport(const calib::MagCalibrationResult& r);

/// Writes every requested file (each atomically). Empty string on success, else the reason; on
/// failure no file of this call is left behind.
std::string writeCalibrationFiles(const calib::MagCalibrationResult& r, std::uint16_t cycle_count,
                                  const CalibrationOutputs& out);

}  // namespace sins::headless
