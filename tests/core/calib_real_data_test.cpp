// Real raw magnetometer (HMC5883L turned through a full sphere, ../shared/data).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "core/calib/axis_map.hpp"
#include "core/calib/mag_alignment.hpp"
#include "core/calib/mag_board.hpp"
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

std::string hmcPath() {
  return std::string(SINS_SHARED_DATA_DIR) + "/hmc5883l_full_sphere.csv";
}

// The issue's variants of the HMC5883L file: one bad row inserted where t = 53.4 s would be.
struct BadRow {
  const char* name;
  Eigen::Vector3d point_uT;
  const char* message;  ///< what the screening must say
};

class CalibRealDataBadRow : public ::testing::TestWithParam<BadRow> {};

TEST_P(CalibRealDataBadRow, Hmc5883lCalibratesAsCleanAndNamesTheRejectedSample) {
  if (!std::ifstream(hmcPath())) {
    GTEST_SKIP() << "not found: " << hmcPath();
  }
  const auto clean = readMagCsv(hmcPath());
  ASSERT_EQ(clean.size(), 8190u);
  auto pts = clean;
  const std::size_t at = 4000;  // 53.4 s at 75 Hz
  pts.insert(pts.begin() + at, GetParam().point_uT);
  const MagCalibrationResult ref = calibrateMagnetometer(clean);
  const MagCalibrationResult r = calibrateMagnetometer(pts);
  ASSERT_TRUE(ref.ok && r.ok) << r.error;
  std::printf("[ metrics  ] %s: %s; b diff %.3g uT, spread %.4f %% (clean %.4f %%)\n",
              GetParam().name, r.screening.c_str(),
              (r.calibration.hard_iron_uT - ref.calibration.hard_iron_uT).norm(),
              r.metrics.variance_percent, ref.metrics.variance_percent);
  EXPECT_TRUE(r.acceptance.accepted);
  EXPECT_EQ(r.calibration.model, MagModel::kFull);
  EXPECT_LT((r.calibration.hard_iron_uT - ref.calibration.hard_iron_uT).cwiseAbs().maxCoeff(),
            0.05);
  EXPECT_LT(std::abs(r.metrics.variance_percent - ref.metrics.variance_percent), 0.01);
  EXPECT_NEAR(r.metrics.gaps_percent, ref.metrics.gaps_percent, 1e-9);
  EXPECT_EQ(r.metrics.sample_count, 8191u);
  EXPECT_EQ(r.metrics.outlier_count, ref.metrics.outlier_count + 1);
  EXPECT_NE(r.screening.find(GetParam().message), std::string::npos) << r.screening;
  EXPECT_NE(r.screening.find("the first is sample 4000"), std::string::npos) << r.screening;
}

INSTANTIATE_TEST_SUITE_P(
    IssueVariants, CalibRealDataBadRow,
    ::testing::Values(
        BadRow{"spike", Eigen::Vector3d(1000, 0, 0), "1 sample far outside the field"},
        BadRow{"1e30", Eigen::Vector3d(1e30, 1e30, 1e30), "1 sample far outside the field"},
        BadRow{"1e300", Eigen::Vector3d(1e300, 1e300, 1e300), "1 sample far outside the field"},
        BadRow{"nan",
               Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN()),
               "1 sample not finite"}),
    [](const auto& info) {
      return std::string("row_") + (info.param.name[0] == '1' ? "x" : "") + info.param.name;
    });

// Magnetometer columns (and accelerometer columns when present) of a CSV with a header row, by
// name: the project's mx,my,mz (uT) / ax,ay,az (m/s^2), or the x-io form "Magnetometer X (uT)" /
// "Accelerometer X (g)".
struct Capture {
  std::vector<Eigen::Vector3d> mag_uT;
  std::vector<Eigen::Vector3d> acc_m_s2;
};

Capture readColumns(const std::string& path) {
  Capture c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    names.push_back(name);
  }
  auto column = [&](std::initializer_list<const char*> candidates) {
    for (const char* candidate : candidates) {
      for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == candidate) {
          return static_cast<int>(i);
        }
      }
    }
    return -1;
  };
  const int mx = column({"mx", "Magnetometer X (uT)"});
  const int ax_si = column({"ax"});
  const int ax_g = column({"Accelerometer X (g)"});
  const int ax = ax_si >= 0 ? ax_si : ax_g;
  const double acc_scale = ax_si >= 0 ? 1.0 : 9.80665;
  if (mx < 0) {
    return c;
  }
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) {
      v.push_back(std::strtod(field.c_str(), nullptr));
    }
    if (v.size() < names.size()) {
      continue;
    }
    c.mag_uT.emplace_back(v[mx], v[mx + 1], v[mx + 2]);
    if (ax >= 0) {
      c.acc_m_s2.emplace_back(acc_scale * Eigen::Vector3d(v[ax], v[ax + 1], v[ax + 2]));
    }
  }
  return c;
}

// "broad/02_x.csv" -> "broad_02_x": test names from file names.
std::string fileTestName(const ::testing::TestParamInfo<const char*>& info) {
  std::string name = info.param;
  name = name.substr(0, name.find('.'));
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) {
      ch = '_';
    }
  }
  return name;
}

class CalibRealDataFile : public ::testing::TestWithParam<const char*> {};

// The sphere captures among the real files: turned through every orientation for calibration.
bool isSphereCapture(const std::string& file) {
  return file == "hmc5883l_full_sphere.csv" || file == "qmc5883l_sphere.csv" ||
         file == "acc_mag_rotation.csv";
}

// The auto calibration against the direct algebraic fit (the full 10-parameter quadric on every
// point, no rejection), the issue's bar for the real files: every file gives a calibration;
// an accepted one is within 2 % (relative) of the direct fit's |m| spread, and one of the same
// (full) model is never more than 2 % worse. The sphere captures are accepted. The other files
// are not calibration captures (BROAD's trials cover the sphere unevenly, some beside magnets;
// Fusion's is hand-held for 135 s): they give lower models or rejections, and the spread of a
// lower model is not comparable with a 10-parameter fit to a patch of the sphere.
TEST_P(CalibRealDataFile, WithinTwoPercentOfTheDirectAlgebraicFit) {
  const std::string path = std::string(SINS_SHARED_DATA_DIR) + "/" + GetParam();
  if (!std::ifstream(path)) {
    GTEST_SKIP() << "not found: " << path;
  }
  const Capture c = readColumns(path);
  ASSERT_GT(c.mag_uT.size(), 1000u);
  MagCalibrationParams direct;
  direct.model = MagModel::kFull;
  direct.outlier_iterations = 0;
  const MagCalibrationResult d = calibrateMagnetometer(c.mag_uT, direct);
  const MagCalibrationResult r = calibrateMagnetometer(c.mag_uT);
  ASSERT_TRUE(r.ok) << r.error;
  const double relative =
      d.ok ? (r.metrics.variance_percent - d.metrics.variance_percent) / d.metrics.variance_percent
           : kNotAvailable;
  std::printf(
      "[ metrics  ] %s: %zu points, model %s, spread %.3f %% (direct fit %s, %+.2f %% "
      "relative), field %.2f uT, gaps %.0f %%, wobble %.2f %%, %zu rejected, accepted %d\n",
      GetParam(), r.metrics.sample_count, magModelName(r.calibration.model),
      r.metrics.variance_percent,
      d.ok ? (std::to_string(d.metrics.variance_percent).substr(0, 5) + " %").c_str() : "failed",
      100.0 * relative, r.calibration.field_uT, r.metrics.gaps_percent, r.metrics.wobble_percent,
      r.metrics.outlier_count, r.acceptance.accepted ? 1 : 0);
  if (!r.screening.empty()) {
    std::printf("[ metrics  ]   screened: %s\n", r.screening.c_str());
  }
  for (const auto& f : r.acceptance.failed_checks) {
    std::printf("[ metrics  ]   failed: %s\n", f.c_str());
  }
  if (!d.ok) {
    std::printf("[ metrics  ]   direct fit: %s\n", d.error.c_str());
  }
  EXPECT_EQ(r.acceptance.accepted, isSphereCapture(GetParam()));
  if (r.acceptance.accepted) {
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_LT(std::abs(relative), 0.02);
  }
  if (d.ok && r.calibration.model == MagModel::kFull) {
    EXPECT_LT(relative, 0.02);
  }
}

// Every real file of ../shared/data with magnetometer samples.
INSTANTIATE_TEST_SUITE_P(SharedData, CalibRealDataFile,
                         ::testing::Values("hmc5883l_full_sphere.csv", "qmc5883l_sphere.csv",
                                           "acc_mag_rotation.csv", "fusion_sensor_data.csv",
                                           "broad/02_undisturbed_slow_rotation_B.csv",
                                           "broad/05_undisturbed_slow_rotation_with_breaks_B.csv",
                                           "broad/07_undisturbed_fast_rotation_B.csv",
                                           "broad/09_undisturbed_fast_rotation_with_breaks_B.csv",
                                           "broad/11_undisturbed_slow_translation_B.csv",
                                           "broad/16_undisturbed_fast_translation_B.csv",
                                           "broad/25_disturbed_tapping_B.csv",
                                           "broad/27_disturbed_phone_vibration_B.csv",
                                           "broad/29_disturbed_stationary_magnet_B.csv",
                                           "broad/31_disturbed_stationary_magnet_D.csv",
                                           "broad/33_disturbed_attached_magnet_2cm.csv",
                                           "broad/35_disturbed_attached_magnet_4cm.csv"),
                         fileTestName);

// Real boards with an accelerometer beside the magnetometer (acc_mag_rotation.csv) or in one
// package (BROAD's myon aktos-t, the rotation trials): the identity map fits, and the measured
// alignment makes the gravity-field angle steadier than the identity does.
class CalibRealDataAlignment : public ::testing::TestWithParam<const char*> {};

TEST_P(CalibRealDataAlignment, IdentityFitsAndTheAlignmentSteadiesTheDipAngle) {
  const std::string path = std::string(SINS_SHARED_DATA_DIR) + "/" + GetParam();
  if (!std::ifstream(path)) {
    GTEST_SKIP() << "not found: " << path;
  }
  const Capture c = readColumns(path);
  ASSERT_EQ(c.mag_uT.size(), c.acc_m_s2.size());
  const MagCalibrationResult cal = calibrateMagnetometer(c.mag_uT, {}, c.acc_m_s2);
  ASSERT_TRUE(cal.ok) << cal.error;
  std::vector<Eigen::Vector3d> m_sensor;
  for (const auto& m : c.mag_uT) {
    m_sensor.push_back(cal.calibration.applyInSensorFrame(m));
  }
  const MagAlignmentResult a =
      estimateMagAlignment(m_sensor, c.acc_m_s2, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(a.ok) << a.error;
  std::printf("[ metrics  ] %s: dip without alignment %.2f +- %.2f deg; %s\n", GetParam(),
              cal.metrics.dip_angle_mean_deg, cal.metrics.dip_angle_std_deg, a.message.c_str());
  EXPECT_TRUE(a.given_map_fits) << a.message;
  EXPECT_EQ(a.axis_map_body_sensor, Eigen::Matrix3d::Identity());
  EXPECT_LE(a.residual_deg, a.given_residual_deg);
  EXPECT_LT(a.residual_deg, 3.0);
  EXPECT_LT(a.alignment_angle_deg, 2.0);
}

INSTANTIATE_TEST_SUITE_P(SharedData, CalibRealDataAlignment,
                         ::testing::Values("acc_mag_rotation.csv",
                                           "broad/02_undisturbed_slow_rotation_B.csv",
                                           "broad/05_undisturbed_slow_rotation_with_breaks_B.csv"),
                         fileTestName);

// BROAD's fast rotation trials cover half the sphere (a rejected diagonal calibration, wobble
// about 40 %) and their "still" samples include turning ones: the rotation that fits is 16-24 deg
// and explains almost nothing, so no alignment is reported rather than a wrong one.
TEST(CalibRealData, UndeterminedAlignmentIsAnErrorNotAnAnswer) {
  for (const char* file : {"broad/07_undisturbed_fast_rotation_B.csv",
                           "broad/09_undisturbed_fast_rotation_with_breaks_B.csv"}) {
    const std::string path = std::string(SINS_SHARED_DATA_DIR) + "/" + file;
    if (!std::ifstream(path)) {
      GTEST_SKIP() << "not found: " << path;
    }
    const Capture c = readColumns(path);
    const MagCalibrationResult cal = calibrateMagnetometer(c.mag_uT, {}, c.acc_m_s2);
    ASSERT_TRUE(cal.ok) << cal.error;
    EXPECT_FALSE(cal.acceptance.accepted);
    std::vector<Eigen::Vector3d> m_sensor;
    for (const auto& m : c.mag_uT) {
      m_sensor.push_back(cal.calibration.applyInSensorFrame(m));
    }
    const MagAlignmentResult a =
        estimateMagAlignment(m_sensor, c.acc_m_s2, Eigen::Matrix3d::Identity());
    std::printf("[ metrics  ] %s: %s\n", file, a.ok ? a.message.c_str() : a.error.c_str());
    EXPECT_FALSE(a.ok);
    EXPECT_NE(a.error.find("the still poses do not determine it"), std::string::npos) << a.error;
    // The board step does not even try on a rejected calibration.
    MagCalibrationResult r = cal;
    const MagBoardCheck board =
        describeBoard(c.mag_uT, c.acc_m_s2, Eigen::Matrix3d::Identity(), &r);
    EXPECT_FALSE(board.measured);
    EXPECT_NE(board.note.find("the calibration was rejected"), std::string::npos) << board.note;
    EXPECT_EQ(r.calibration.alignment_body, Eigen::Matrix3d::Identity());
  }
}

}  // namespace
}  // namespace sins::calib
