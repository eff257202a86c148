// `sins-studio --headless upload`: a calibration file to the device over a serial port.
#include "app/headless/upload_command.hpp"

#include <QCoreApplication>
#include <QTextStream>
#include <QTimer>

#include "app/headless/command_support.hpp"
#include "app/headless/headless.hpp"
#include "core/calib/motioncal_packet.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "io/device/calibration_upload.hpp"
#include "io/serial/serial_source.hpp"

namespace sins::headless {
namespace {

const QString kCommand = QStringLiteral("upload");

}  // namespace

int runUpload(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Send a magnetometer calibration (JSON, C header or INI written by calibrate) to the\n"
      "device: the UPLOAD_CALIBRATION frame, then READ_CALIBRATION, compared bit for bit; or\n"
      "MotionCal's 68-byte packet with --motioncal (no read-back in that protocol).\n"
      "A rejected calibration is refused unless --force is given.\n"
      "Exit codes: 0 uploaded (and verified), 1 error."));
  const QCommandLineOption port({QStringLiteral("p"), QStringLiteral("port")},
                                QStringLiteral("Serial device (/dev/ttyUSB0, ttyACM0, a pty)."),
                                QStringLiteral("DEVICE"));
  const QCommandLineOption baud(QStringLiteral("baud"), QStringLiteral("Baud rate."),
                                QStringLiteral("N"), QStringLiteral("921600"));
  const QCommandLineOption calibration(QStringLiteral("calibration"),
                                       QStringLiteral("Calibration file (required)."),
                                       QStringLiteral("FILE"));
  const QCommandLineOption motioncal(QStringLiteral("motioncal"),
                                     QStringLiteral("Send MotionCal's 68-byte packet."));
  const QCommandLineOption force(QStringLiteral("force"),
                                 QStringLiteral("Upload a rejected calibration too."));
  parser.addOptions({port, baud, calibration, motioncal, force});
  if (const auto code = parseCommandLine(
          parser, args, kCommand,
          QStringLiteral("--port DEVICE --calibration FILE [--motioncal] [--baud N] [--force]")))
    return *code;
  if (!parser.isSet(port) || !parser.isSet(calibration))
    return fail(kCommand, QStringLiteral("--port and --calibration are required (see --help)"));
  const io::MagCalibrationFileResult file = io::readMagCalibrationFile(parser.value(calibration));
  if (!file.ok)
    return fail(kCommand, "calibration " + file.error);
  if (!file.record.accepted && !parser.isSet(force))
    return fail(kCommand, QStringLiteral("the calibration was rejected when it was made; "
                                         "calibrate again, or upload it with --force"));
  io::SerialSettings settings;
  settings.port = parser.value(port);
  bool ok_number = false;
  settings.baud_rate = parser.value(baud).toInt(&ok_number);
  if (!ok_number || settings.baud_rate <= 0)
    return fail(kCommand, QStringLiteral("--baud must be a positive integer"));

  io::SerialSource source(settings);
  QString error;
  bool done = false;
  io::CalibrationUploader uploader(&source);
  QObject::connect(&uploader, &io::CalibrationUploader::finished,
                   [&](const io::CalibrationUploadResult& r) {
                     done = r.ok;
                     error = r.error;
                     QCoreApplication::quit();
                   });
  source.start();
  const calib::MagCalibration& cal = file.record.calibration;
  QTimer::singleShot(0, [&] {
    if (parser.isSet(motioncal)) {
      const calib::MotionCalPacket p = calib::motionCalPacket(cal);
      done = source.sendToDevice(
          QByteArray(reinterpret_cast<const char*>(p.data()), static_cast<qsizetype>(p.size())));
      if (!done)
        error = QStringLiteral("cannot write to the port");
      QTimer::singleShot(100, [] { QCoreApplication::quit(); });  // let the bytes drain
    } else if (!uploader.upload(io::toWireCalibration(cal))) {
      error = QStringLiteral("cannot send to the port");
      QCoreApplication::quit();
    }
  });
  QCoreApplication::exec();
  source.stop();
  if (!done)
    return fail(kCommand,
                QStringLiteral("upload to %1 failed: %2")
                    .arg(settings.port, error.isEmpty() ? QStringLiteral("no answer") : error));
  QTextStream(stdout) << (parser.isSet(motioncal)
                              ? QStringLiteral("sent MotionCal packet (68 bytes) to %1\n")
                              : QStringLiteral("uploaded to %1 and read back bit for bit\n"))
                             .arg(settings.port);
  return kExitOk;
}

}  // namespace sins::headless
