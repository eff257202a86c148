// Real raw magnetometer (HMC5883L turned through a full sphere, ../shared/data).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/calib/mag_calibration.hpp"

namespace sins::calib {
namespace {

// Tiny reader for "t,mx,my,mz" (uT) with a header row; the general importer lives in io/.
std::vector<Eigen::Vector3d> readMagCsv(const std::string& path) {
  std::vector<Eigen::Vector3d> pts;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    double t = 0, x = 0, y = 0, z = 0;
    char c1 = 0, c2 = 0, c3 = 0;
    std::istringstream ss(line);
    if (ss >> t >> c1 >> x >> c2 >> y >> c3 >> z && c1 == ',' && c2 == ',' && c3 == ',') {
      pts.emplace_back(x, y, z);
    }
  }
  return pts;
}

TEST(CalibRealData, Hmc5883lFullSphereSpreadShrinksTenfold) {
  const std::string path = std::string(SINS_SHARED_DATA_DIR) + "/hmc5883l_full_sphere.csv";
  if (!std::ifstream(path)) {
    GTEST_SKIP() << "not found: " << path;
  }
  const auto pts = readMagCsv(path);
  ASSERT_EQ(pts.size(), 8190u);
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(r.ok) << r.error;
  const double before = 100.0 * r.metrics.raw_field.std_uT / r.metrics.raw_field.mean_uT;
  const double after = r.metrics.variance_percent;
  std::printf(
      "[ metrics  ] hmc5883l: model %s, |m| std/mean %.3f %% before, %.3f %% after (%.1fx), "
      "field %.2f uT, b = (%.2f, %.2f, %.2f) uT +- (%.3f, %.3f, %.3f), outliers %zu, "
      "gaps %.0f %%, wobble %.2f %%, fit error %.3f %%, cond %.3g, accepted %d\n",
      magModelName(r.calibration.model), before, after, before / after, r.calibration.field_uT,
      r.calibration.hard_iron_uT.x(), r.calibration.hard_iron_uT.y(),
      r.calibration.hard_iron_uT.z(), r.metrics.hard_iron_sigma_uT.x(),
      r.metrics.hard_iron_sigma_uT.y(), r.metrics.hard_iron_sigma_uT.z(), r.metrics.outlier_count,
      r.metrics.gaps_percent, r.metrics.wobble_percent, r.metrics.fit_error_percent,
      r.metrics.condition_number, r.acceptance.accepted ? 1 : 0);
  for (const auto& f : r.acceptance.failed_checks) {
    std::printf("[ metrics  ]   failed: %s\n", f.c_str());
  }
  EXPECT_EQ(r.calibration.model, MagModel::kFull);
  EXPECT_LT(after * 10.0, before);
  EXPECT_GT(r.calibration.field_uT, 22.0);
  EXPECT_LT(r.calibration.field_uT, 67.0);
}

}  // namespace
}  // namespace sins::calib
