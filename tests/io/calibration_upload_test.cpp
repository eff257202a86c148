#include "io/device/calibration_upload.hpp"

#include <QBuffer>
#include <QTimer>

#include <gtest/gtest.h>

#include "io/simdev/simulated_device_source.hpp"
#include "io/source/io_device_source.hpp"
#include "io_test_support.hpp"

namespace {

using namespace sins::io;
using sins::io::test::coreApp;
using sins::io::test::spinUntil;

sins_wire_calibration_t someCalibration() {
  sins_wire_calibration_t c{};
  c.hard_iron_uT[0] = 25.125f;
  c.hard_iron_uT[1] = -15.0625f;
  c.hard_iron_uT[2] = 1.0f / 3.0f;
  const float m[9] = {1.01f, 0.02f, -0.003f, 0.02f, 0.98f, 0.004f, -0.003f, 0.004f, 1.005f};
  for (int i = 0; i < 9; ++i)
    c.soft_iron[i] = m[i];
  return c;
}

/// A device that ignores the first `drop` commands, then answers like firmware would, optionally
/// returning a damaged calibration.
class FakeDevice : public DataSource {
 public:
  int drop = 0;
  bool tamper = false;
  std::uint8_t upload_status = SINS_WIRE_STATUS_OK;
  int received = 0;
  QString description() const override { return QStringLiteral("fake"); }
  void start() override { setState(SourceState::Connected, QString()); }
  void stop() override {}
  bool sendToDevice(const QByteArray& bytes) override {
    ++received;
    if (drop-- > 0)
      return true;
    std::vector<sins::wire::Event> events;
    decoder_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), bytes.size(), events);
    QByteArray reply;
    std::uint8_t buf[SINS_WIRE_MAX_FRAME];
    for (const auto& e : events) {
      const auto& cmd = std::get<sins::wire::CommandEvent>(e);
      if (cmd.type == SINS_WIRE_TYPE_UPLOAD_CALIBRATION) {
        stored_ = cmd.calibration;
        sins_wire_ack_t a{cmd.seq, cmd.type, upload_status, 0};
        reply.append(reinterpret_cast<const char*>(buf), sins_wire_encode_ack(buf, sizeof buf, &a));
      } else if (cmd.type == SINS_WIRE_TYPE_READ_CALIBRATION) {
        sins_wire_calibration_t c = stored_;
        if (tamper)
          c.soft_iron[4] = std::nextafter(c.soft_iron[4], 2.0f);
        reply.append(
            reinterpret_cast<const char*>(buf),
            sins_wire_encode_calibration(buf, sizeof buf, cmd.seq, SINS_WIRE_CAL_VALID, &c));
      }
    }
    QTimer::singleShot(0, this, [this, reply] { deliverBytes(reply); });
    return true;
  }

 private:
  sins::wire::BinaryDecoder decoder_;
  sins_wire_calibration_t stored_{};
};

CalibrationUploadResult runUpload(DataSource& source, CalibrationUploadSettings settings = {}) {
  CalibrationUploader up(&source, settings);
  std::optional<CalibrationUploadResult> result;
  QObject::connect(&up, &CalibrationUploader::finished,
                   [&](const CalibrationUploadResult& r) { result = r; });
  EXPECT_TRUE(up.upload(someCalibration()));
  spinUntil([&] { return result.has_value(); }, 3000);
  EXPECT_TRUE(result.has_value()) << "no outcome";
  return result.value_or(CalibrationUploadResult{});
}

TEST(CalibrationUpload, AgainstTheSimulatedDeviceReadBackMatchesBitForBit) {
  coreApp();
  SimulatedSourceSettings s;
  s.device.scenario.duration_s = 30.0;
  SimulatedDeviceSource device(s);
  device.start();
  const CalibrationUploadResult r = runUpload(device);
  EXPECT_TRUE(r.ok) << r.error.toStdString();
  EXPECT_EQ(r.upload_attempts, 1);
  EXPECT_EQ(r.read_attempts, 1);
  EXPECT_TRUE(compareCalibrations(someCalibration(), r.read_back).isEmpty());
  ASSERT_TRUE(device.device()->storedCalibration().has_value());
  EXPECT_TRUE(
      compareCalibrations(someCalibration(), *device.device()->storedCalibration()).isEmpty());
  EXPECT_TRUE(device.device()->deviceInfo().flags & SINS_WIRE_INFO_FLAG_CALIBRATED);
}

TEST(CalibrationUpload, RetriesALostCommandWithTheSameSequenceNumber) {
  coreApp();
  FakeDevice device;
  device.drop = 1;
  device.start();
  const CalibrationUploadResult r = runUpload(device, {50, 3});
  EXPECT_TRUE(r.ok) << r.error.toStdString();
  EXPECT_EQ(r.upload_attempts, 2);
  EXPECT_EQ(device.received, 3);
}

TEST(CalibrationUpload, SilentDeviceTimesOutAfterTheAttempts) {
  coreApp();
  QBuffer sink;
  ASSERT_TRUE(sink.open(QIODevice::ReadWrite));  // swallows every command
  IoDeviceSource silent(&sink);
  silent.start();
  const CalibrationUploadResult r = runUpload(silent, {30, 3});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.upload_attempts, 3);
  EXPECT_NE(r.error.indexOf("no ACK"), -1) << r.error.toStdString();
}

TEST(CalibrationUpload, OneUlpDifferenceInTheReadBackIsAFailure) {
  coreApp();
  FakeDevice device;
  device.tamper = true;
  device.start();
  const CalibrationUploadResult r = runUpload(device, {50, 3});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.indexOf("soft_iron[4]"), -1) << r.error.toStdString();
}

TEST(CalibrationUpload, NakIsReportedWithItsReason) {
  coreApp();
  FakeDevice device;
  device.upload_status = SINS_WIRE_STATUS_STORAGE_ERROR;
  device.start();
  const CalibrationUploadResult r = runUpload(device, {50, 3});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.indexOf("storage error"), -1) << r.error.toStdString();
}

}  // namespace
