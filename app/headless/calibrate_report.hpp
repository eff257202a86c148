#pragma once
// The calibration step shared by `calibrate` and `demo`: fit, write the files, print the report.
#include <QString>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/calib/mag_calibration.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "io/file/output_transaction.hpp"

namespace sins::headless {

struct CalibrationOutputs {
  QString json;              ///< required
  QString c_header;          ///< empty: not written
  QString ini;               ///< empty: not written
  QString motioncal;         ///< MotionCal's 68-byte packet; empty: not written
  bool header_time = false;  ///< the creation time in the C header's comment
};

/// Human-readable metrics and verdict (several lines, each ending in '\n').
std::string calibrationReport(const calib::MagCalibrationResult& r);

/// Adds every requested file to `files`; they are written, all or nothing, when the caller
/// commits the transaction together with its other outputs.
void addCalibrationFiles(io::OutputTransaction& files, const io::MagCalibrationRecord& record,
                         const CalibrationOutputs& out);

}  // namespace sins::headless
