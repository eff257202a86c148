#include "app/headless/calibrate_report.hpp"

#include <cmath>
#include <cstdio>

#include "core/calib/motioncal_packet.hpp"
#include "io/calib/mag_calibration_file.hpp"

namespace sins::headless {
namespace {

std::string line(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

std::string calibrationReport(const calib::MagCalibrationResult& r) {
  const auto& m = r.metrics;
  const auto& c = r.calibration;
  std::string s;
  s += std::string("model: ") + calib::magModelName(c.model) + " (" + r.model_reason + ")\n";
  s += line("points: %.0f (%.0f used, %.0f rejected)\n", static_cast<double>(m.sample_count),
            static_cast<double>(m.inlier_count), static_cast<double>(m.outlier_count));
  if (!r.screening.empty())
    s += "screened out: " + r.screening + "\n";
  const std::size_t residual_outliers = m.outlier_count - m.nonfinite_count - m.far_count;
  if (residual_outliers > 0)
    s += line("residual outliers: %.0f samples off the fitted ellipsoid, rejected\n",
              static_cast<double>(residual_outliers));
  s += line("hard iron b: %.3f %.3f %.3f uT\n", c.hard_iron_uT.x(), c.hard_iron_uT.y(),
            c.hard_iron_uT.z());
  for (int i = 0; i < 3; ++i)
    s += line(i == 0 ? "soft iron W: %.5f %.5f %.5f\n" : "             %.5f %.5f %.5f\n",
              c.soft_iron_W(i, 0), c.soft_iron_W(i, 1), c.soft_iron_W(i, 2));
  s += line("field: %.2f uT (raw |m| %.2f .. %.2f uT)\n", m.field_uT, m.raw_field.min_uT,
            m.raw_field.max_uT);
  s += line("fit error: %.3f uT (%.2f %%), variance %.2f %%\n", m.fit_error_uT, m.fit_error_percent,
            m.variance_percent);
  s += line("gaps: %.1f %%, wobble %.2f %%, condition number %.3g\n", m.gaps_percent,
            m.wobble_percent, m.condition_number);
  if (std::isfinite(m.dip_angle_mean_deg))
    s += line("dip angle: %.2f deg (std %.2f deg)\n", m.dip_angle_mean_deg, m.dip_angle_std_deg);
  if (r.acceptance.accepted) {
    s += "verdict: ACCEPTED\n";
  } else {
    s += "verdict: REJECTED\n";
    for (const auto& why : r.acceptance.failed_checks)
      s += "  - " + why + "\n";
  }
  return s;
}

void addCalibrationFiles(io::OutputTransaction& files, const io::MagCalibrationRecord& record,
                         const CalibrationOutputs& out) {
  files.add(out.json).write(io::magCalibrationToJson(record));
  if (!out.c_header.isEmpty())
    files.add(out.c_header).write(io::magCalibrationToCHeader(record, out.header_time));
  if (!out.ini.isEmpty())
    files.add(out.ini).write(io::magCalibrationToIni(record));
  if (!out.motioncal.isEmpty()) {
    const calib::MotionCalPacket p = calib::motionCalPacket(record.calibration);
    files.add(out.motioncal).write(std::string(p.begin(), p.end()));
  }
}

}  // namespace sins::headless
