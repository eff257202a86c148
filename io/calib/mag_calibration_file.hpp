#pragma once
// Magnetometer calibration files: JSON (the full record, read back with validation), a C header
// for firmware, and an INI form. Doubles are written with 17 significant digits (JSON: Qt's
// shortest round-trip form), so every export reads back bit for bit.
//
// All formats state the model m_cal = W (m_raw - b) in uT, in the magnetometer's sensor frame
// with axis order X, Y, Z; W is written row-major.
#include <QString>
#include <cstdint>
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
  std::uint16_t rm3100_cycle_count = 200;  ///< sensor setting the points were taken with
  std::string created_utc;                 ///< ISO 8601, e.g. 2026-12-13T03:55:00Z
  std::string app_version;                 ///< sins::kVersion of the writer
};

/// A record from a fit result, stamped with the current UTC time and this app's version.
MagCalibrationRecord makeMagCalibrationRecord(const calib::MagCalibrationResult& result,
                                              std::uint16_t rm3100_cycle_count);

struct MagCalibrationFileResult {
  bool ok = false;
  std::string error;  ///< every problem found, one per line, each naming its field
  MagCalibrationRecord record;
};

// JSON
std::string magCalibrationToJson(const MagCalibrationRecord& record);
MagCalibrationFileResult magCalibrationFromJson(const std::string& json);

// C header: static const float mag_hard_iron[3], mag_soft_iron[3][3], mag_field_uT.
std::string magCalibrationToCHeader(const MagCalibrationRecord& record);
MagCalibrationFileResult magCalibrationFromCHeader(const std::string& header);

// INI: section [mag_calibration], vectors as space-separated numbers.
std::string magCalibrationToIni(const MagCalibrationRecord& record);
MagCalibrationFileResult magCalibrationFromIni(const std::string& ini);

/// Reads a whole file; false with the reason in *error.
bool readTextFile(const QString& path, std::string* text, std::string* error);

/// Writes (io::writeFileAtomically) / reads the JSON file. The format is chosen by the caller for
/// the other forms.
std::string writeMagCalibrationJsonFile(const QString& path, const MagCalibrationRecord& record);
MagCalibrationFileResult readMagCalibrationJsonFile(const QString& path);

}  // namespace sins::io
