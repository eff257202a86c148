#pragma once
// Exports decoded samples as CSV for pandas / PlotJuggler: header `t,gx,gy,gz,ax,ay,az,mx,my,mz`,
// SI units (s, rad/s, m/s^2, µT). One row per sample in time order; the other sensor's fields are
// empty ("no sample"), which is also what the project's CSV importer expects.
#include <QString>

#include <cstdio>
#include <vector>

#include "core/types/samples.hpp"

class QIODevice;

namespace sins::io {

class CsvSampleWriter {
 public:
  /// Writes the header line to `out` (not owned, open for writing).
  explicit CsvSampleWriter(QIODevice* out);
  /// Appends samples (each vector sorted by time). False after a write error.
  bool write(const std::vector<ImuSample>& imu, const std::vector<MagSample>& mag);
  bool ok() const { return ok_; }
  long long rowsWritten() const { return rows_; }

 private:
  bool writeLine(const char* line, int n);

  QIODevice* out_;
  bool ok_ = true;
  long long rows_ = 0;
};

inline constexpr const char* kCsvSampleHeader = "t,gx,gy,gz,ax,ay,az,mx,my,mz";

}  // namespace sins::io
