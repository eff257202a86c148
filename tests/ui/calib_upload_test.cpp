// Issue #10: the calibration wizard, opened from the main window and wired by the real worker
// thread, uploads its calibration to the simulated device with the ACK / retry / read-back
// protocol (bit-exact read-back shown on the export page), refuses clearly when no device is
// connected, and "apply to the live fusion" puts the calibration into the running pipeline.
#include <QAbstractButton>
#include <QSignalSpy>
#include <QtTest/QtTest>

#include <optional>

#include "core/sim/simulator.hpp"
#include "gui_test_support.hpp"
#include "io/device/calibration_upload.hpp"
#include "ui/calib/calibration_session.hpp"
#include "ui/calib/calibration_wizard.hpp"
#include "ui/calib/export_page.hpp"
#include "ui/main_window.hpp"
#include "ui/worker/worker_thread.hpp"
#include "worker_test_support.hpp"

using namespace sins;
using namespace sins::ui;

namespace {

sim::Recording tumble() {
  sim::ScenarioConfig scenario = sim::scenarioDefaults("calibration-tumble");
  scenario.poses = 60;
  scenario.duration_s = 150.0;
  scenario.initial_rest_s = 4.0;
  scenario.tumble_stop_s = 0.3;
  sim::DeviceConfig device;
  device.mag.hard_iron_uT = Eigen::Vector3d(25.0, -12.0, 40.0);
  return sim::simulate(scenario, device, 2027);
}

QAbstractButton* button(CalibrationWizard* wizard, const char* name) {
  return wizard->findChild<QAbstractButton*>(QString::fromLatin1(name));
}

}  // namespace

class CalibUploadTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void uploadsWithBitExactReadBackAndAppliesToTheLiveFusion() {
    MainWindow window;
    WorkerThread worker;
    worker.attach(&window);
    window.openCalibrationWizard();
    CalibrationWizard* wizard = window.calibrationWizard();
    QVERIFY(wizard);
    auto* session = wizard->findChild<CalibrationSession*>();
    QVERIFY(session);

    // A finished, accepted calibration: the session driven on the simulated tumble.
    const sim::Recording rec = tumble();
    QVERIFY2(rec.ok, rec.error.c_str());
    wizard->next();
    button(wizard, "startHold")->click();
    feedSamples(*session, rec.imu, rec.mag, 0.0, 3.5);
    wizard->next();
    button(wizard, "startCapture")->click();
    double t = 3.5;
    for (; t < rec.mag.back().t_s && session->step() == CalibrationSession::Step::kCapture;
         t += 1.0)
      feedSamples(*session, rec.imu, rec.mag, t, t + 1.0);
    QVERIFY(session->result().has_value());
    QVERIFY(session->result()->acceptance.accepted);
    wizard->next();  // results
    wizard->next();  // verify
    wizard->next();  // export
    QCOMPARE(wizard->currentId(), int(CalibrationWizard::kExportPage));
    const calib::MagCalibration cal = session->result()->calibration;

    // No device connected: a clear refusal on the export page.
    QSignalSpy upload_spy(worker.worker(), &FusionWorker::calibrationUploadFinished);
    button(wizard, "uploadCalibration")->click();
    QTRY_COMPARE_WITH_TIMEOUT(upload_spy.count(), 1, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(
        wizard->exportPage()->statusText().contains(QStringLiteral("no device connected")), 2000);
    QVERIFY(wizard->exportPage()->statusText().contains(QStringLiteral("Upload failed")));
    std::printf("[upload] without a device: %s\n", qPrintable(wizard->exportPage()->statusText()));

    // The simulated device (wire protocol, implements UPLOAD/READ_CALIBRATION).
    const test::ConnectionWatch watch(worker.worker());
    QVERIFY(test::connectSimulatedDevice(window, watch, QStringLiteral("static")));

    button(wizard, "uploadCalibration")->click();
    QTRY_COMPARE_WITH_TIMEOUT(upload_spy.count(), 2, 10000);
    const auto result = upload_spy.at(1).at(0).value<io::CalibrationUploadResult>();
    QVERIFY2(result.ok, qPrintable(result.error));
    QCOMPARE(io::compareCalibrations(toWireCalibration(cal), result.read_back), QString());
    QTRY_VERIFY_WITH_TIMEOUT(
        wizard->exportPage()->statusText().contains(QStringLiteral("bit for bit")), 2000);
    std::printf("[upload] simulated device: %s (upload attempts %d, read attempts %d)\n",
                qPrintable(wizard->exportPage()->statusText()), result.upload_attempts,
                result.read_attempts);

    // Apply: the running pipeline now holds this calibration.
    QSignalSpy applied_spy(worker.worker(), &FusionWorker::settingsApplied);
    button(wizard, "applyCalibration")->click();
    QTRY_COMPARE_WITH_TIMEOUT(applied_spy.count(), 1, 3000);
    const auto applied = applied_spy.at(0).at(0).value<AppliedParams>();
    QVERIFY(applied.mag_calibration_set);
    for (int k = 0; k < 3; ++k)
      QCOMPARE(applied.mag_hard_iron_uT[std::size_t(k)], cal.hard_iron_uT[k]);
    QVERIFY(wizard->exportPage()->statusText().contains(QStringLiteral("Applied")));
    emit window.disconnectRequested();
    QTRY_COMPARE_WITH_TIMEOUT(watch.state, ConnectionState::kDisconnected, 3000);
  }
};

QTEST_MAIN(CalibUploadTest)
#include "calib_upload_test.moc"
