#pragma once
// Magnetometer calibration files: JSON (the full record, read back with validation), a C header
// for firmware, and an INI form. Doubles are written with 17 significant digits (JSON: Qt's
// shortest round-trip form), so every export reads back bit for bit.
//
// All formats state the model m_cal = W (m_raw - b) in uT, in the magnetometer's sensor frame
// with axis order X, Y, Z (W row-major), then the board description: m_body = A P m_cal with P
// the signed axis permutation (text "+y,-x,+z", core/calib/axis_map.hpp) and A the measured
// alignment rotation. Every format carries the verdict (accepted) and the device and RM3100 cycle
// count the user gave, or "unknown"; all of them are read by readMagCalibrationFile.
#include <QString>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/calib/mag_calibration.hpp"

namespace sins::io {

/// Everything a calibration file holds.
struct MagCalibrationRecord {
  calib::MagCalibration calibration;
  calib::MagCalibrationMetrics metrics;
  std::string model_reason;
  bool accepted = false;
  std::vector<std::string> failed_checks;
  std::string device = "unknown";  ///< the magnetometer, as the user named it
  /// Sensor setting the points were taken with; nullopt = unknown (no counts gain exported).
  std::optional<std::uint16_t> rm3100_cycle_count;
  std::string created_utc;  ///< ISO 8601, e.g. 2026-12-13T03:55:00Z
  std::string app_version;  ///< sins::kVersion of the writer
};

/// A record from a fit result, stamped with the current UTC time and this app's version.
MagCalibrationRecord makeMagCalibrationRecord(const calib::MagCalibrationResult& result,
                                              std::optional<std::uint16_t> rm3100_cycle_count,
                                              std::string device = "unknown");

struct MagCalibrationFileResult {
  bool ok = false;
  std::string error;  ///< every problem found, one per line, each naming its field
  MagCalibrationRecord record;
};

// JSON
std::string magCalibrationToJson(const MagCalibrationRecord& record);
MagCalibrationFileResult magCalibrationFromJson(const std::string& json);

// C header (C99): SINS_MAG_CAL_ACCEPTED 0/1, SINS_MAG_CAL_FIELD_UT, sins_mag_cal_hard_iron_uT[3],
// sins_mag_cal_soft_iron[3][3], sins_mag_cal_body_from_sensor[3][3] (A P), the RM3100 gain
// SINS_MAG_CAL_COUNTS_PER_UT when the cycle count is known, and static inline apply functions
// (uT or counts in, body-frame uT out). Defining SINS_MAG_CAL_REQUIRE_ACCEPTED before including
// it makes a rejected calibration an #error. The content depends only on the calibration; the
// creation time is written (as a comment) only when with_time is set.
std::string magCalibrationToCHeader(const MagCalibrationRecord& record, bool with_time = false);
MagCalibrationFileResult magCalibrationFromCHeader(const std::string& header);

// INI: section [mag_calibration], vectors as space-separated numbers.
std::string magCalibrationToIni(const MagCalibrationRecord& record);
MagCalibrationFileResult magCalibrationFromIni(const std::string& ini);

/// Reads a whole file; false with the reason in *error.
bool readTextFile(const QString& path, std::string* text, std::string* error);

/// Writes (through io/file's output layer) / reads the JSON file. The format is chosen by the
/// caller for the other forms.
std::string writeMagCalibrationJsonFile(const QString& path, const MagCalibrationRecord& record);
MagCalibrationFileResult readMagCalibrationJsonFile(const QString& path);

/// Reads any format written above, recognised by its content (JSON object, [mag_calibration]
/// section, or the header's SINS_MAG_CAL_ macros). Errors start with the path.
MagCalibrationFileResult readMagCalibrationFile(const QString& path);

}  // namespace sins::io
