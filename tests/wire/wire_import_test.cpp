#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/wire/sensor_file_import.hpp"
#include "wire/wire_test_stream.hpp"

namespace sins::wire {
namespace {

const std::string kProjectHeader = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";

TEST(Import, ProjectCsvIsSiByDefault) {
  const auto r = importSensorText(kProjectHeader +
                                  "0,0.1,0.2,0.3,0,0,9.81,20,0,-40\n"
                                  "0.01,0.1,0.2,0.3,0,0,9.81,,,\n"
                                  "0.02,0.1,0.2,0.3,0,0,9.81,20,0,-40\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.format, StreamFormat::Csv);
  ASSERT_EQ(r.imu.size(), 3u);
  ASSERT_EQ(r.mag.size(), 2u);  // empty fields: no sample; the repeat is real (hold off)
  EXPECT_DOUBLE_EQ(r.imu[1].gyro_body_rad_s.y(), 0.2);
  EXPECT_DOUBLE_EQ(r.imu[1].acc_body_m_s2.z(), 9.81);
  EXPECT_DOUBLE_EQ(r.mag[1].t_s, 0.02);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Import, UnitOptionsForTheProjectCsv) {
  ImportOptions o;
  o.units.gyro = GyroUnit::DegPerSecond;
  o.units.accel = AccelUnit::StandardGravity;
  o.units.mag = MagUnit::Gauss;
  auto r = importSensorText(kProjectHeader + "0,180,0,0,0,0,1,0.5,0,0\n", o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_NEAR(r.imu[0].gyro_body_rad_s.x(), kPi, 1e-12);
  EXPECT_NEAR(r.imu[0].acc_body_m_s2.z(), kStandardGravity_m_s2, 1e-12);
  EXPECT_NEAR(r.mag[0].mag_sensor_uT.x(), 50.0, 1e-12);
  o.units.mag = MagUnit::NanoTesla;
  r = importSensorText(kProjectHeader + "0,0,0,0,0,0,1,48000,0,0\n", o);
  EXPECT_NEAR(r.mag[0].mag_sensor_uT.x(), 48.0, 1e-12);
}

TEST(Import, UnitsReadFromHeaderText) {
  const auto r = importSensorText(
      "time [ms],gyro_x [deg/s],gyro_y [deg/s],gyro_z [deg/s],acc_x [m/s^2],acc_y [m/s^2],"
      "acc_z [m/s^2],mag_x [nT],mag_y [nT],mag_z [nT]\n"
      "1500,90,0,0,0,0,9.8,30000,0,0\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.imu[0].t_s, 1.5);
  EXPECT_NEAR(r.imu[0].gyro_body_rad_s.x(), kPi / 2, 1e-12);
  EXPECT_NEAR(r.mag[0].mag_sensor_uT.x(), 30.0, 1e-12);
}

TEST(Import, BadRowsBecomeWarningsWithLineNumbers) {
  const auto r = importSensorText(kProjectHeader +
                                  "0,0,0,0,0,0,9.8,1,2,3\n"
                                  "0.01,0,0,0,0,0,nan,1,2,3\n"  // line 3
                                  "0.02,0,0,0\n"                // line 4
                                  "\n"                          // line 5: empty, skipped
                                  "0.03,0,0,0,0,0,9.8,1,,3\n"   // line 6
                                  "0.04,0,0,0,0,0,9.8,1,2,3\r\n");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.imu.size(), 2u);
  EXPECT_EQ(r.bad_rows, 3u);
  ASSERT_EQ(r.warnings.size(), 3u);
  EXPECT_EQ(r.warnings[0].line, 3u);
  EXPECT_EQ(r.warnings[1].line, 4u);
  EXPECT_EQ(r.warnings[2].line, 6u);
  EXPECT_NE(r.warnings[1].text.find("fewer fields"), std::string::npos);
}

TEST(Import, ClearErrorsForUnusableFiles) {
  auto r = importSensorText("t,gx,gy,gz,ax,ay,az,mx (furlong),my,mz\n0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("unknown unit 'furlong'"), std::string::npos) << r.error;
  r = importSensorText("hello world\n1,2,3\n");
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.error.empty());
  r = importSensorText(kProjectHeader);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "no data rows");
  r = importSensorFile("/nonexistent/file.csv");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot open"), std::string::npos);
}

TEST(Import, SortsRowsOutOfTimeOrderAndSaysSo) {
  const auto r = importSensorText(kProjectHeader + "0.02,0,0,0,0,0,1,,,\n0.01,0,0,0,0,0,2,,,\n");
  ASSERT_TRUE(r.ok);
  EXPECT_DOUBLE_EQ(r.imu[0].t_s, 0.01);
  EXPECT_DOUBLE_EQ(r.imu[0].acc_body_m_s2.z(), 2.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].text.find("sorted"), std::string::npos);
}

TEST(Import, RawTextFile) {
  const auto r =
      importSensorText("Cal1:0,0,0\rRaw:0,0,8192,0,0,0,100,0,0\rRaw:0,0,8192,0,0,0,101,0,0\r");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.format, StreamFormat::RawText);
  EXPECT_EQ(r.imu.size(), 2u);
  EXPECT_NEAR(r.mag[1].mag_sensor_uT.x(), 10.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.imu[1].t_s, 0.01);
  ASSERT_EQ(r.warnings.size(), 1u);  // the Cal1: line
  EXPECT_EQ(r.warnings[0].line, 1u);
}

TEST(Import, BinaryWireStream) {
  const auto frames = test::makeFrames(400, true, 9, false);
  const auto bytes = test::concat(frames);
  const auto r =
      importSensorText(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.format, StreamFormat::Binary);
  EXPECT_EQ(r.imu.size(), 300u);
  EXPECT_EQ(r.mag.size(), 100u);
}

std::string sharedFile(const char* name) {
  return std::string(SINS_SHARED_DATA_DIR) + "/" + name;
}

TEST(Import, FusionSensorDataHasOneGAtRest) {
  const std::string path = sharedFile("fusion_sensor_data.csv");
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " absent";
  const auto r = importSensorFile(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.bad_rows, 0u);
  EXPECT_EQ(r.imu.size(), 13514u);
  // The first half second is at rest: |a| = 1 g within 2 %, |w| below 2 deg/s.
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_NEAR(r.imu[i].acc_body_m_s2.norm() / kStandardGravity_m_s2, 1.0, 0.02) << i;
    EXPECT_LT(r.imu[i].gyro_body_rad_s.norm(), 2.0 * kDegToRad) << i;
  }
  // Sample-and-hold magnetometer: a value mostly lasts 5 rows (~20 Hz of new values over 135 s);
  // 2669 changes, counted independently with Python's csv module.
  EXPECT_EQ(r.mag.size(), 2669u);
  for (const auto& m : r.mag) {
    ASSERT_GT(m.mag_sensor_uT.norm(), 30.0);
    ASSERT_LT(m.mag_sensor_uT.norm(), 60.0);
  }
  ImportOptions all;
  all.mag_hold = MagHoldMode::Off;
  EXPECT_EQ(importSensorFile(path, all).mag.size(), 13514u);
}

TEST(Import, MagnetometerOnlyCsv) {
  const std::string path = sharedFile("hmc5883l_full_sphere.csv");
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << path << " absent";
  const auto r = importSensorFile(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.imu.empty());
  EXPECT_EQ(r.mag.size(), 8190u);
  EXPECT_NEAR(r.mag[0].mag_sensor_uT.x(), 24.1284, 1e-12);
}

}  // namespace
}  // namespace sins::wire
