// Real recording without truth (xioTechnologies/Fusion sensor_data.csv, see
// ../shared/data/README.md): both modes must run through it without NaN; gate statistics are
// printed for the closing note. Skips if the file is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/ahrs/ahrs.hpp"

namespace sins::ahrs {
namespace {

struct CsvRow {
  double t_s;
  double v[9];
};

/// Tiny reader for the 10-column file (deg/s, g, uT); returns false with a message on bad rows.
bool readFusionCsv(const std::string& path, std::vector<CsvRow>& rows, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  std::string line;
  std::getline(in, line);  // header
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty())
      continue;
    std::stringstream ss(line);
    CsvRow r{};
    std::string cell;
    int col = 0;
    while (std::getline(ss, cell, ',') && col < 10) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str()) {
        error = "line " + std::to_string(line_no) + ": not a number";
        return false;
      }
      if (col == 0)
        r.t_s = x;
      else
        r.v[col - 1] = x;
      ++col;
    }
    if (col != 10) {
      error = "line " + std::to_string(line_no) + ": expected 10 columns";
      return false;
    }
    rows.push_back(r);
  }
  return true;
}

class AhrsRealData : public ::testing::TestWithParam<AhrsMode> {};

TEST_P(AhrsRealData, FusionSensorDataRunsWithoutNaN) {
  const std::string path = std::string(SINS_SHARED_DATA_DIR) + "/fusion_sensor_data.csv";
  if (!std::ifstream(path))
    GTEST_SKIP() << path << " not present";
  std::vector<CsvRow> rows;
  std::string error;
  ASSERT_TRUE(readFusionCsv(path, rows, error)) << error;
  ASSERT_GT(rows.size(), 10000u);

  AhrsParams p;
  p.mode = GetParam();
  p.frame = NavFrame::kEnu;
  Ahrs ahrs(p);
  Eigen::Vector3d last_mag(NAN, NAN, NAN);
  int nan_outputs = 0, aligned = 0;
  double max_rate = 0.0;
  for (const CsvRow& r : rows) {
    // Sample-and-hold magnetometer: an unchanged value is not a new sample.
    const Eigen::Vector3d mag(r.v[6], r.v[7], r.v[8]);
    if (mag != last_mag) {
      ahrs.updateMag(MagSample{r.t_s, mag});
      last_mag = mag;
    }
    ImuSample imu;
    imu.t_s = r.t_s;
    imu.gyro_body_rad_s = Eigen::Vector3d(r.v[0], r.v[1], r.v[2]) * kDegToRad;
    imu.acc_body_m_s2 = Eigen::Vector3d(r.v[3], r.v[4], r.v[5]) * kStandardGravity_m_s2;
    const AhrsOutput out = ahrs.updateImu(imu);
    if (!out.q_nav_body.coeffs().allFinite() || !out.p_diag.allFinite() ||
        !out.gyro_bias_rad_s.allFinite())
      ++nan_outputs;
    if (out.aligned)
      ++aligned;
    max_rate = std::max(max_rate, imu.gyro_body_rad_s.norm());
  }
  const AhrsCounters& k = ahrs.counters();
  const AhrsOutput& last = ahrs.state().last_output;
  std::printf(
      "[ahrs] fusion_sensor_data.csv %s: %llu IMU, %llu mag samples (max rate %.0f deg/s); acc "
      "used %llu rejected %llu; mag used %llu, rejected norm %llu dip %llu new-reference %llu "
      "hold-off %llu no-acc %llu stale %llu; rest %llu; bias (%.3f %.3f %.3f) deg/s; final rpy "
      "(%.1f %.1f %.1f) deg\n",
      toString(p.mode), static_cast<unsigned long long>(k.imu_samples),
      static_cast<unsigned long long>(k.mag_samples), max_rate * kRadToDeg,
      static_cast<unsigned long long>(k.acc_used), static_cast<unsigned long long>(k.acc_rejected),
      static_cast<unsigned long long>(k.mag_used),
      static_cast<unsigned long long>(k.mag_rejected_norm),
      static_cast<unsigned long long>(k.mag_rejected_dip),
      static_cast<unsigned long long>(k.mag_new_reference),
      static_cast<unsigned long long>(k.mag_holdoff),
      static_cast<unsigned long long>(k.mag_unused_no_acc),
      static_cast<unsigned long long>(k.mag_stale), static_cast<unsigned long long>(k.rest_samples),
      last.gyro_bias_rad_s.x() * kRadToDeg, last.gyro_bias_rad_s.y() * kRadToDeg,
      last.gyro_bias_rad_s.z() * kRadToDeg, last.euler.roll_rad * kRadToDeg,
      last.euler.pitch_rad * kRadToDeg, last.euler.yaw_rad * kRadToDeg);
  EXPECT_EQ(nan_outputs, 0);
  EXPECT_EQ(k.imu_bad_input, 0u);
  EXPECT_GT(aligned, static_cast<int>(rows.size()) - 400);  // aligned within ~4 s at 100 Hz
  EXPECT_GT(k.mag_used, 100u);
  EXPECT_GT(k.acc_used, k.acc_rejected);
  // The recording starts and ends at rest on a table: the final tilt is small.
  EXPECT_LT(std::abs(last.euler.roll_rad) * kRadToDeg, 10.0);
  EXPECT_LT(std::abs(last.euler.pitch_rad) * kRadToDeg, 10.0);
}

INSTANTIATE_TEST_SUITE_P(Modes, AhrsRealData, ::testing::Values(AhrsMode::kSeed, AhrsMode::kMekf),
                         [](const auto& info) { return std::string(toString(info.param)); });

}  // namespace
}  // namespace sins::ahrs
