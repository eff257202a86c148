#include "io/record/csv_export.hpp"

#include <QBuffer>

#include <gtest/gtest.h>

namespace {

using namespace sins;

TEST(CsvSampleWriter, WritesHeaderAndTimeOrderedRowsThatParseBackExactly) {
  QBuffer out;
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  io::CsvSampleWriter w(&out);
  std::vector<ImuSample> imu(2);
  imu[0].t_s = 0.0;
  imu[0].gyro_body_rad_s = {0.1, -0.2, 1.0 / 3.0};
  imu[0].acc_body_m_s2 = {0.0, 0.0, 9.80665};
  imu[1].t_s = 0.01;
  imu[1].gyro_body_rad_s = {1e-9, 0.0, -3.5};
  std::vector<MagSample> mag(1);
  mag[0].t_s = 0.005;
  mag[0].mag_sensor_uT = {20.5, -3.25, 45.125};
  ASSERT_TRUE(w.write(imu, mag));
  EXPECT_EQ(w.rowsWritten(), 3);
  const QList<QByteArray> lines = out.data().split('\n');
  ASSERT_EQ(lines.size(), 5);  // header, 3 rows, trailing empty
  EXPECT_EQ(lines[0], QByteArray("t,gx,gy,gz,ax,ay,az,mx,my,mz"));
  const QList<QByteArray> r0 = lines[1].split(',');
  ASSERT_EQ(r0.size(), 10);
  EXPECT_EQ(r0[3].toDouble(), 1.0 / 3.0);
  EXPECT_EQ(r0[6].toDouble(), 9.80665);
  EXPECT_TRUE(r0[7].isEmpty() && r0[8].isEmpty() && r0[9].isEmpty());
  const QList<QByteArray> r1 = lines[2].split(',');  // the mag sample comes second (t = 5 ms)
  ASSERT_EQ(r1.size(), 10);
  EXPECT_EQ(r1[0].toDouble(), 0.005);
  EXPECT_TRUE(r1[1].isEmpty());
  EXPECT_EQ(r1[9].toDouble(), 45.125);
  EXPECT_EQ(lines[3].split(',')[1].toDouble(), 1e-9);
}

TEST(CsvSampleWriter, ReportsAWriteError) {
  QBuffer closed;  // not open: every write fails
  io::CsvSampleWriter w(&closed);
  EXPECT_FALSE(w.ok());
  EXPECT_FALSE(w.write(std::vector<ImuSample>(1), {}));
}

}  // namespace
