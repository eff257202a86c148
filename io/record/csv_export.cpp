#include "io/record/csv_export.hpp"

#include <QIODevice>

namespace sins::io {

CsvSampleWriter::CsvSampleWriter(QIODevice* out) : out_(out) {
  const QByteArray header = QByteArray(kCsvSampleHeader) + '\n';
  ok_ = out_ && out_->write(header) == header.size();
}

bool CsvSampleWriter::writeLine(const char* line, int n) {
  if (n <= 0 || !out_ || out_->write(line, n) != n)
    ok_ = false;
  else
    ++rows_;
  return ok_;
}

bool CsvSampleWriter::write(const std::vector<ImuSample>& imu, const std::vector<MagSample>& mag) {
  // %.17g round-trips a double exactly; a merge keeps the rows in time order.
  char line[512];
  std::size_t i = 0, m = 0;
  while (ok_ && (i < imu.size() || m < mag.size())) {
    int n = 0;
    if (m >= mag.size() || (i < imu.size() && imu[i].t_s <= mag[m].t_s)) {
      const ImuSample& s = imu[i++];
      n = std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,,,\n", s.t_s,
                        s.gyro_body_rad_s.x(), s.gyro_body_rad_s.y(), s.gyro_body_rad_s.z(),
                        s.acc_body_m_s2.x(), s.acc_body_m_s2.y(), s.acc_body_m_s2.z());
    } else {
      const MagSample& s = mag[m++];
      n = std::snprintf(line, sizeof line, "%.17g,,,,,,,%.17g,%.17g,%.17g\n", s.t_s,
                        s.mag_sensor_uT.x(), s.mag_sensor_uT.y(), s.mag_sensor_uT.z());
    }
    writeLine(line, n);
  }
  return ok_;
}

}  // namespace sins::io
