#pragma once
// Characterisation of an IMU from a static capture: static statistics, the Allan deviation of all
// six axes with the noise terms read off, the tuning a fusion filter loads, and a comparison with
// the ADIS16470 datasheet. Plain C++; the headless command and the GUI view both call this.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/allan.hpp"
#include "core/analysis/allan_readoff.hpp"
#include "core/analysis/noise_tuning.hpp"
#include "core/analysis/static_analysis.hpp"
#include "core/types/samples.hpp"

namespace sins::analysis {

/// ADIS16470 datasheet (typical values, specifications table). Its in-run bias stability is the
/// Allan floor (minimum) itself; the IEEE bias instability B of the read-off is floor / 0.664.
struct Adis16470Datasheet {
  static constexpr double kGyroArw_deg_sqrt_h = 0.34;               ///< angle random walk
  static constexpr double kGyroBiasStability_deg_h = 8.0;           ///< in-run bias stability
  static constexpr double kGyroNoiseDensity_deg_s_sqrt_hz = 0.008;  ///< rate noise density
  static constexpr double kAccVrw_m_s_sqrt_h = 0.037;               ///< velocity random walk
  static constexpr double kAccBiasStability_ug = 13.0;              ///< in-run bias stability
};

inline constexpr int kAxisCount = 6;
/// Axis names in the order of Characterization::axes: gyro x y z, then accelerometer x y z.
inline constexpr std::array<const char*, kAxisCount> kAxisNames = {"gx", "gy", "gz",
                                                                   "ax", "ay", "az"};

struct AxisCharacterization {
  std::string name;  ///< gx .. az
  bool gyro = true;  ///< gyro axis (rad/s) or accelerometer axis (m/s^2)
  AllanCurve allan;
  NoiseReadOff noise;
};

/// One row of "this unit vs datasheet", in display units.
/// Row indices of Characterization::datasheet.
enum DatasheetRowIndex : int {
  kRowGyroArw = 0,
  kRowGyroNoiseDensity = 1,
  kRowGyroBiasFloor = 2,  ///< Allan minimum, vs the datasheet's in-run bias stability
  kRowGyroBiasIeee = 3,   ///< B = minimum / 0.664, vs datasheet / 0.664
  kRowAccVrw = 4,
  kRowAccBiasFloor = 5,
  kRowAccBiasIeee = 6,
  kDatasheetRowCount = 7,
};

struct DatasheetRow {
  std::string quantity;        ///< e.g. "gyro angle random walk"
  std::string unit;            ///< e.g. "deg/sqrt(h)"
  std::array<double, 3> axes;  ///< per axis, NaN where the curve does not show the term
  double measured = 0.0;       ///< RMS over the axes that show it, NaN if none
  double datasheet = 0.0;      ///< typical datasheet value
  double ratio = 0.0;          ///< measured / datasheet (NaN if not measured)
  std::string note;            ///< e.g. "tau = 210 s", "record too short"
};

struct CharacterizationOptions {
  AllanOptions allan;  ///< its progress() sees the overall fraction over all six axes
  ReadOffOptions read_off;
};

struct Characterization {
  bool ok = false;
  std::string error;
  bool cancelled = false;
  StaticAnalysis static_analysis;
  std::array<AxisCharacterization, kAxisCount> axes;
  NoiseTuning tuning;
  std::vector<DatasheetRow> datasheet;
  std::vector<std::string> warnings;  ///< e.g. timestamp gaps (Allan assumes uniform sampling)
};

Characterization characterize(std::span<const ImuSample> samples,
                              const CharacterizationOptions& options = {});

// Unit conversions for display.
inline constexpr double kSecondsPerHour = 3600.0;
/// rad/sqrt(s) -> deg/sqrt(h)
inline double toDegPerSqrtHour(double rad_sqrt_s) {
  return rad_sqrt_s * kRadToDeg * 60.0;
}
/// rad/s -> deg/h
inline double toDegPerHour(double rad_s) {
  return rad_s * kRadToDeg * kSecondsPerHour;
}
/// m/s/sqrt(s) -> m/s/sqrt(h)
inline double toMetresPerSecondPerSqrtHour(double m_s_sqrt_s) {
  return m_s_sqrt_s * 60.0;
}
/// m/s^2 -> micro-g (standard gravity)
inline double toMicroG(double m_s2) {
  return m_s2 / kStandardGravity_m_s2 * 1e6;
}

}  // namespace sins::analysis
