// `upload` over pseudo-terminals: to `sins-sim --pty`, which answers like the firmware
// (UPLOAD_CALIBRATION -> ACK, READ_CALIBRATION -> CALIBRATION), read back bit for bit; and
// MotionCal's packet to a pty the test holds, byte for byte.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

#include <string>

#include "app/headless/headless.hpp"
#include "core/calib/motioncal_packet.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "io/file/output_file.hpp"
#include "io/pty_pair.hpp"

namespace sins::headless {
namespace {

QCoreApplication* app() {
  static int argc = 1;
  static char name[] = "upload_command_test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* instance = QCoreApplication::instance()
                                          ? QCoreApplication::instance()
                                          : new QCoreApplication(argc, argv);
  return instance;
}

// A calibration file as `calibrate` writes it.
QString writeCalibration(const QTemporaryDir& dir, bool accepted) {
  io::MagCalibrationRecord rec;
  rec.calibration.hard_iron_uT = Eigen::Vector3d(12.345678, -3.25, 40.1);
  rec.calibration.soft_iron_W << 1.02, 0.011, -0.005, 0.011, 0.98, 0.002, -0.005, 0.002, 1.0;
  rec.calibration.field_uT = 48.7;
  rec.accepted = accepted;
  rec.created_utc = "2026-12-17T06:00:00Z";
  const QString path = dir.filePath(accepted ? "cal.ini" : "rejected.json");
  EXPECT_TRUE(io::writeFileAtomically(
                  path, accepted ? io::magCalibrationToIni(rec) : io::magCalibrationToJson(rec))
                  .empty());
  return path;
}

TEST(UploadCommand, ToTheSimulatorReadsBackBitForBit) {
  app();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QProcess sim;
  sim.start(SINS_SIM_EXE, {"--pty", "--scenario", "static", "--duration", "60"});
  ASSERT_TRUE(sim.waitForStarted(5000));
  ASSERT_TRUE(sim.waitForReadyRead(5000));
  const QString line = QString::fromLocal8Bit(sim.readLine()).trimmed();
  ASSERT_TRUE(line.startsWith("PTY ")) << line.toStdString();
  const QString port = line.mid(4);
  EXPECT_EQ(run({"upload", "--port", port, "--calibration", writeCalibration(dir, true)}), 0);
  // A rejected calibration is refused before anything is sent.
  EXPECT_EQ(run({"upload", "--port", port, "--calibration", writeCalibration(dir, false)}),
            kExitError);
  sim.terminate();
  sim.waitForFinished(5000);
}

TEST(UploadCommand, MotionCalPacketGoesOutByteForByte) {
  app();
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  io::test::Pty pty;
  ASSERT_TRUE(pty.open());
  const QString file = writeCalibration(dir, true);
  EXPECT_EQ(run({"upload", "--port", pty.slave_path, "--calibration", file, "--motioncal"}), 0);
  const QByteArray sent = pty.readAvailable();
  const io::MagCalibrationFileResult rec = io::readMagCalibrationFile(file);
  ASSERT_TRUE(rec.ok) << rec.error;
  const calib::MotionCalPacket expected = calib::motionCalPacket(rec.record.calibration);
  EXPECT_EQ(sent, QByteArray(reinterpret_cast<const char*>(expected.data()),
                             static_cast<qsizetype>(expected.size())));
}

}  // namespace
}  // namespace sins::headless
