// The calibration wizard driven through its slots as the engine will drive it: hold still,
// capture with coverage and cue, an accepted result that can be exported, and a one-axis capture
// that ends in "not enough coverage", names the missing directions and cannot be exported.
#include <QAbstractButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest/QtTest>

#include <cmath>

#include "gui_test_support.hpp"
#include "ui/calib/calibration_wizard.hpp"
#include "ui/calib/capture_page.hpp"
#include "ui/calib/hold_still_page.hpp"
#include "ui/calib/results_page.hpp"
#include "ui/gl/point_cloud_view.hpp"

using namespace sins::ui;

namespace {

MagPointBatch tumblePoints(int n, bool one_axis) {
  MagPointBatch b;
  for (int i = 0; i < n; ++i) {
    const double a = i * 0.05, e = one_axis ? 0.0 : std::asin(std::fmod(i * 0.618, 2.0) - 1.0);
    const float x = float(std::cos(e) * std::cos(a)), y = float(std::cos(e) * std::sin(a)),
                z = float(std::sin(e));
    b.mag_sensor_uT.push_back({10.0f + 50.0f * x, -5.0f + 45.0f * y, 15.0f + 42.0f * z});
    b.t_s.push_back(i * 0.01);
    b.cell.push_back(i % 100);
    b.excluded.push_back(false);
  }
  return b;
}

CoverageState coverage(float fraction, const char* sentence) {
  CoverageState c;
  for (int i = 0; i < 100; ++i) {
    const float z = 1.0f - (2.0f * i + 1.0f) / 100.0f, r = std::sqrt(1.0f - z * z);
    c.cell_centres.push_back({r * std::cos(2.4f * i), r * std::sin(2.4f * i), z});
    c.cell_fill.push_back(i < int(fraction * 100) ? 1.0f : 0.0f);
  }
  c.coverage_fraction = fraction;
  c.point_count = 4000;
  c.has_next_direction = true;
  c.next_direction_sensor = {0, 0, -1};
  c.next_sentence = sentence;
  return c;
}

CalibrationResultCard card(bool accepted, const MagPointBatch& raw) {
  CalibrationResultCard r;
  r.accepted = accepted;
  r.summary = accepted ? "Calibration accepted: all checks passed."
                       : "Not enough coverage: directions around +Z and -Z were never visited.";
  r.checks.push_back({"Coverage", accepted ? "92 %" : "31 %", ">= 80 %", accepted,
                      accepted ? "" : "missing +Z and -Z"});
  r.checks.push_back({"Residual |m| spread", "0.41 µT", "<= 1.0 µT", true, ""});
  r.fit.valid = true;
  r.fit.centre_uT = {10, -5, 15};
  r.fit.shape = {50, 0, 0, 0, 45, 0, 0, 0, 42};
  r.fit.field_uT = 47;
  for (std::size_t i = 0; i < raw.mag_sensor_uT.size(); ++i) {
    const auto& p = raw.mag_sensor_uT[i];
    const float u[3] = {(p[0] - 10) / 50, (p[1] + 5) / 45, (p[2] - 15) / 42};
    r.calibrated_uT.push_back({47 * u[0], 47 * u[1], 47 * u[2]});
    r.t_s.push_back(raw.t_s[i]);
    r.magnitude_raw_uT.push_back(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
    r.magnitude_calibrated_uT.push_back(47.0f);
  }
  return r;
}

}  // namespace

class CalibrationWizardTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void completesAnAcceptedCalibration() {
    CalibrationWizard wizard;
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kSourcePage));
    wizard.next();

    QSignalSpy hold_spy(&wizard, &CalibrationWizard::holdStillRequested);
    wizard.holdStillPage()->findChild<QAbstractButton*>(QStringLiteral("startHold"))->click();
    QCOMPARE(hold_spy.count(), 1);
    QCOMPARE(hold_spy.at(0).at(0).value<CalibrationCaptureSettings>().rm3100_cycle_count, 200);
    StillnessResult moved;
    moved.still = false;
    moved.message = "The board moved during the hold; lay it flat and retry.";
    wizard.onStillnessResult(moved);
    QVERIFY(!wizard.holdStillPage()->isComplete());
    QVERIFY(wizard.holdStillPage()->resultText().contains(QStringLiteral("moved")));
    StillnessResult still;
    still.still = true;
    still.duration_s = 3.0;
    still.acc_norm_m_s2 = 9.806;
    wizard.onStillnessResult(still);
    QVERIFY(wizard.holdStillPage()->isComplete());
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kCapturePage));

    QSignalSpy start_spy(&wizard, &CalibrationWizard::captureStartRequested);
    wizard.capturePage()->findChild<QAbstractButton*>(QStringLiteral("startCapture"))->click();
    QCOMPARE(start_spy.count(), 1);
    const MagPointBatch points = tumblePoints(4000, false);
    wizard.onMagPoints(points);
    wizard.onCoverage(coverage(0.6f, "Turn the board so that +Z points down."));
    wizard.onLiveFit(card(true, points).fit, {QStringLiteral("offset 10.0 / -5.0 / 15.0 µT"),
                                              QStringLiteral("residual 0.41 µT")});
    QCOMPARE(wizard.capturePage()->cueText(),
             QStringLiteral("Turn the board so that +Z points down."));
    QCOMPARE(wizard.capturePage()->coveragePercent(), 60);
    QCOMPARE(wizard.capturePage()->cloud()->pointCount(), 4000);
    QVERIFY(!wizard.capturePage()->isComplete());
    wizard.onCaptureFinished(QStringLiteral("Coverage and fit thresholds met."));
    QVERIFY(wizard.capturePage()->isComplete());
    QTest::qWait(200);
    test::screenshot(&wizard, QStringLiteral("calibration_step3_capture"));
    wizard.next();

    wizard.onResult(card(true, points));
    QVERIFY(wizard.resultsPage()->isComplete());
    QCOMPARE(wizard.resultsPage()->checksTable()->rowCount(), 2);
    QCOMPARE(wizard.resultsPage()->checksTable()->item(0, 3)->text(), QStringLiteral("PASS"));
    QTest::qWait(200);
    test::screenshot(&wizard, QStringLiteral("calibration_step4_result"));
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kVerifyPage));
    wizard.onVerifyMagnitude(0.0, 47.1);
    wizard.onVerifyMagnitude(0.1, 46.9);
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kExportPage));

    QSignalSpy export_spy(&wizard, &CalibrationWizard::exportRequested);
    wizard.exportPage()->requestExport(CalibrationExportFormat::kJson,
                                       QStringLiteral("/tmp/c.json"));
    QCOMPARE(export_spy.count(), 1);
    QCOMPARE(export_spy.at(0).at(1).toString(), QStringLiteral("/tmp/c.json"));
    wizard.onExportResult(true, QStringLiteral("Saved /tmp/c.json"));
    QVERIFY(wizard.exportPage()->statusText().contains(QStringLiteral("Saved")));
  }

  void oneAxisCaptureCannotBeExported() {
    CalibrationWizard wizard;
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    wizard.next();
    StillnessResult still;
    still.still = true;
    wizard.onStillnessResult(still);
    wizard.next();
    const MagPointBatch points = tumblePoints(2000, true);
    wizard.onMagPoints(points);
    wizard.onCoverage(coverage(0.31f, "Turn the board so that +Z points up."));
    wizard.onCaptureFinished(QStringLiteral("Stopped on request."));
    wizard.next();
    wizard.onResult(card(false, points));
    QVERIFY(!wizard.resultsPage()->isComplete());
    QVERIFY(wizard.resultsPage()->summaryText().contains(QStringLiteral("Not enough coverage")));
    QVERIFY(wizard.resultsPage()->summaryText().contains(QStringLiteral("+Z")));
    QCOMPARE(wizard.resultsPage()->checksTable()->item(0, 3)->text(), QStringLiteral("FAIL"));
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    wizard.next();  // refused: the page is not complete
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::kResultsPage));
  }
};

QTEST_MAIN(CalibrationWizardTest)
#include "calibration_wizard_test.moc"
