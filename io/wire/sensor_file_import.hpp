#pragma once
// Sensor files to SI samples, without any widget (in the spirit of PlotJuggler's DataLoadCSV):
// the project CSV, Fusion-style CSV with units in the header, MotionCal/Adafruit Raw: text and
// raw binary wire streams. Bad rows become warnings with line numbers; the rest still loads.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/wire/csv_schema.hpp"
#include "io/wire/mag_change_filter.hpp"
#include "io/wire/stream_decoder.hpp"

namespace sins::wire {

struct ImportOptions {
  StreamFormat format = StreamFormat::Auto;  ///< Auto: detected from the content
  CsvUnitOverrides units;  ///< CSV: units forced over the header's (header has none: SI)
  /// CSV: emit a magnetometer sample only when its value changes. Auto = on for Fusion-style
  /// headers (that logger holds the last value), off otherwise (the project CSV marks "no
  /// sample" with empty fields, so a repeated value there is a real measurement).
  MagHoldMode mag_hold = MagHoldMode::Auto;
  double raw_sample_rate_hz = 100.0;  ///< Raw: lines carry no time; k-th line at k / rate
  std::size_t max_warnings = 100;     ///< stored; further ones are only counted
};

struct ImportMessage {
  std::size_t line = 0;  ///< 1-based line number; 0 when it concerns the whole file
  std::string text;
};

struct ImportResult {
  bool ok = false;
  std::string error;  ///< why nothing could be imported (ok == false)
  StreamFormat format = StreamFormat::Auto;
  std::vector<ImuSample> imu;  ///< SI, in time order
  std::vector<MagSample> mag;  ///< SI, in time order
  std::vector<ImportMessage> warnings;
  std::size_t warnings_not_stored = 0;  ///< beyond max_warnings
  std::size_t rows = 0;                 ///< data rows / lines / frames read
  std::size_t bad_rows = 0;             ///< rows skipped with a warning
};

ImportResult importSensorText(std::string_view content, const ImportOptions& options = {});
ImportResult importSensorFile(const std::string& path, const ImportOptions& options = {});

}  // namespace sins::wire
