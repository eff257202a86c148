// The board description in the calibration wizard: the axis-map field of step 1 refuses text
// that is not a signed axis permutation, and on a simulated board whose magnetometer is turned
// 90 deg about z (wired +y,-x,+z) and tilted by a few degrees, the final fit rejects the default
// map naming the wiring, and with that wiring accepts and exports the measured tilt.
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <Eigen/Geometry>
#include <cstdio>
#include <string>

#include "core/calib/axis_map.hpp"
#include "core/sim/simulator.hpp"
#include "gui_test_support.hpp"
#include "io/calib/mag_calibration_file.hpp"
#include "ui/calib/calibration_session.hpp"
#include "ui/calib/calibration_wizard.hpp"
#include "ui/calib/results_page.hpp"
#include "ui/calib/source_page.hpp"

using namespace sins;
using namespace sins::ui;

namespace {

const Eigen::Vector3d kTilt_deg(1.5, -2.0, 0.0);  // the mounting tilt on top of the 90 deg turn

/// The project's calibration tumble; the magnetometer's rotation vector (body -> sensor axes)
/// is 90 deg about z plus the tilt, so body x = sensor +y, body y = sensor -x.
sim::Recording turnedBoard(Eigen::Matrix3d* body_from_sensor) {
  sim::ScenarioConfig scenario = sim::scenarioDefaults("calibration-tumble");
  scenario.poses = 60;
  scenario.duration_s = 150.0;
  scenario.tumble_stop_s = 0.5;
  sim::DeviceConfig device;
  const Eigen::Matrix3d R_mag_body =
      (Eigen::AngleAxisd(90.0 * kDegToRad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(kTilt_deg.norm() * kDegToRad, kTilt_deg.normalized()))
          .toRotationMatrix();
  const Eigen::AngleAxisd as_vector(R_mag_body);
  device.mag.misalignment_deg = as_vector.axis() * as_vector.angle() * kRadToDeg;
  sim::Recording rec = sim::simulate(scenario, device, 31);
  *body_from_sensor = rec.errors.mag.R_mag_body.transpose();
  return rec;
}

CalibrationSession* captureWith(const sim::Recording& rec, const std::string& axis_map,
                                QObject* parent) {
  auto* session = new CalibrationSession(parent);
  CalibrationCaptureSettings settings;
  std::string error;
  settings.axis_map_body_sensor = *calib::parseAxisMap(axis_map, &error);
  session->startCapture(settings);
  feedSamples(*session, rec.imu, rec.mag, 0.0, 1e9);
  session->stopCapture();
  return session;
}

double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle() * kRadToDeg;
}

}  // namespace

class CalibBoardTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void axisMapFieldRefusesNonsense() {
    CalibrationWizard wizard;
    SourcePage* page = wizard.sourcePage();
    auto* edit = page->findChild<QLineEdit*>(QStringLiteral("axisMap"));
    auto* error = page->findChild<QLabel*>(QStringLiteral("axisMapError"));
    QVERIFY(edit && error);
    QCOMPARE(edit->text(), QStringLiteral("+x,+y,+z"));
    QVERIFY(page->isComplete());
    QCOMPARE(page->settings().axis_map_body_sensor, Eigen::Matrix3d::Identity());
    QSignalSpy complete_spy(page, &QWizardPage::completeChanged);
    edit->setText(QStringLiteral("+x,+x,+z"));
    QVERIFY(!page->isComplete());
    QVERIFY(complete_spy.count() >= 1);
    QVERIFY2(error->text().contains(QStringLiteral("e.g. \"+y,-x,+z\"")),
             qPrintable(error->text()));
    edit->setText(QStringLiteral("+y,-x,+z"));
    QVERIFY(page->isComplete());
    QVERIFY(error->text().isEmpty());
    QCOMPARE(calib::axisMapText(page->settings().axis_map_body_sensor), std::string("+y,-x,+z"));
  }

  void wrongAxisMapIsRejectedAndTheRightOneAligned() {
    Eigen::Matrix3d truth;
    const sim::Recording rec = turnedBoard(&truth);
    QVERIFY2(rec.ok, rec.error.c_str());
    QObject owner;

    // The default map does not fit this board: rejected, naming the wiring.
    CalibrationSession* wrong = captureWith(rec, "+x,+y,+z", &owner);
    QVERIFY(wrong->result() && wrong->result()->ok);
    QVERIFY(wrong->boardCheck().measured);
    QVERIFY(!wrong->result()->acceptance.accepted);
    const std::string& why = wrong->result()->acceptance.failed_checks.back();
    QVERIFY2(why.find("wired as +y,-x,+z") != std::string::npos, why.c_str());
    QTemporaryDir dir;
    const QString rejected = dir.filePath(QStringLiteral("rejected.json"));
    wrong->exportCalibration(CalibrationExportFormat::kJson, rejected);
    QVERIFY(!QFile::exists(rejected));

    // The right map: accepted, and the exported file holds the measured tilt.
    CalibrationSession* right = captureWith(rec, "+y,-x,+z", &owner);
    QVERIFY(right->result() && right->result()->ok);
    const calib::MagBoardCheck& board = right->boardCheck();
    QVERIFY(board.measured);
    std::printf("[ board ] %s; error %.3f deg\n", board.note.c_str(),
                angleDeg(right->result()->calibration.alignment_body *
                             right->result()->calibration.axis_map_body_sensor,
                         truth));
    QVERIFY2(right->result()->acceptance.accepted, board.note.c_str());
    const QString json = dir.filePath(QStringLiteral("board.json"));
    right->exportCalibration(CalibrationExportFormat::kJson, json);
    const io::MagCalibrationFileResult back = io::readMagCalibrationJsonFile(json);
    QVERIFY2(back.ok, back.error.c_str());
    const calib::MagCalibration& cal = back.record.calibration;
    QCOMPARE(calib::axisMapText(cal.axis_map_body_sensor), std::string("+y,-x,+z"));
    QVERIFY(angleDeg(cal.alignment_body * cal.axis_map_body_sensor, truth) < 0.2);
    QVERIFY(std::abs(Eigen::AngleAxisd(cal.alignment_body).angle() * kRadToDeg - kTilt_deg.norm()) <
            0.2);
    QVERIFY(std::isfinite(back.record.metrics.alignment_residual_deg));
  }
};

QTEST_MAIN(CalibBoardTest)
#include "calib_board_test.moc"
