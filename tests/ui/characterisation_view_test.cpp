// Issue #11, GUI: the characterisation window opened from the main window captures a static
// recording from the simulated device (paced 20x real time) through the real worker thread,
// analyses it off the GUI thread, and its table "this unit vs datasheet" shows the same figures
// as `--headless characterize` on the same samples; both exports load back.
#include <QAbstractButton>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <cstdio>

#include "app/headless/headless.hpp"
#include "core/analysis/noise_tuning.hpp"
#include "gui_test_support.hpp"
#include "save_faults_support.hpp"
#include "ui/main_window.hpp"
#include "ui/plot/log_log_plot.hpp"
#include "ui/views/characterisation_view.hpp"
#include "ui/worker/worker_thread.hpp"
#include "worker_test_support.hpp"

using namespace sins;
using namespace sins::ui;

namespace {

bool writeCsv(const QString& path, const std::vector<ImuSample>& samples) {
  std::FILE* f = std::fopen(path.toLocal8Bit().constData(), "w");
  if (!f)
    return false;
  std::fprintf(f, "t,gx,gy,gz,ax,ay,az,mx,my,mz\n");
  for (const ImuSample& s : samples)
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,,,\n", s.t_s, s.gyro_body_rad_s.x(),
                 s.gyro_body_rad_s.y(), s.gyro_body_rad_s.z(), s.acc_body_m_s2.x(),
                 s.acc_body_m_s2.y(), s.acc_body_m_s2.z());
  return std::fclose(f) == 0;
}

QString formatted(const QJsonValue& v) {
  return v.isDouble() ? QString::number(v.toDouble(), 'g', 4) : QStringLiteral("n/a");
}

}  // namespace

class CharacterisationViewTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void liveCaptureMatchesHeadlessCharacterize() {
    WorkerOptions options;
    options.sim_speed = 20.0;  // 200 Hz device paced at 20x real time
    MainWindow window;
    WorkerThread worker(options);
    worker.attach(&window);
    window.openCharacterisation();
    CharacterisationView* view = window.characterisationView();
    QVERIFY(view);
    QVERIFY(QTest::qWaitForWindowExposed(view));

    const test::ConnectionWatch watch(worker.worker());
    QVERIFY(test::connectSimulatedDevice(window, watch, QStringLiteral("static")));

    view->findChild<QAbstractButton*>(QStringLiteral("startCapture"))->click();
    QVERIFY(view->capturing());
    constexpr double kCapture_s = 50.0;  // the simulated static scenario lasts 60 s
    auto elapsed = [view] {
      const auto& s = view->capturedSamples();
      return s.empty() ? 0.0 : s.back().t_s - s.front().t_s;
    };
    QTRY_VERIFY_WITH_TIMEOUT(elapsed() >= kCapture_s, 60000);
    QVERIFY(view->statusText().contains(QStringLiteral("samples")));
    QSignalSpy finished(view, &CharacterisationView::analysisFinished);
    view->findChild<QAbstractButton*>(QStringLiteral("stopCapture"))->click();
    QVERIFY(!view->capturing());
    emit window.disconnectRequested();
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QVERIFY2(finished.at(0).at(0).toBool(), qPrintable(finished.at(0).at(1).toString()));
    const std::size_t n = view->capturedSamples().size();
    std::printf("[charact] captured %zu samples (%.1f s at 200 Hz)\n", n, elapsed());
    QVERIFY(n >= std::size_t(kCapture_s * 200.0 * 0.99));

    // The same samples through the headless command.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString csv = dir.filePath("capture.csv"), json = dir.filePath("noise.json");
    QVERIFY(writeCsv(csv, view->capturedSamples()));
    QCOMPARE(headless::run({"characterize", "--input", csv, "--out", json}), 0);
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonArray rows = QJsonDocument::fromJson(f.readAll())["datasheet_comparison"].toArray();
    QTableWidget* table = view->table();
    QCOMPARE(table->rowCount(), int(rows.size()));
    QCOMPARE(rows.size(), qsizetype(analysis::kDatasheetRowCount));
    for (int r = 0; r < table->rowCount(); ++r) {
      const QJsonObject row = rows[r].toObject();
      QCOMPARE(table->item(r, 0)->text(), row["quantity"].toString());
      QCOMPARE(table->item(r, 5)->text(), formatted(row["measured"]));
      QCOMPARE(table->item(r, 6)->text(), formatted(row["datasheet"]));
      const QJsonArray axes = row["axes"].toArray();
      for (int k = 0; k < 3; ++k)
        QCOMPARE(table->item(r, 2 + k)->text(), formatted(axes[k]));
      std::printf("[charact] %-52s GUI %-9s headless %-9s datasheet %s\n",
                  qPrintable(table->item(r, 0)->text()), qPrintable(table->item(r, 5)->text()),
                  qPrintable(formatted(row["measured"])), qPrintable(table->item(r, 6)->text()));
    }
    // Both bias conventions are in the table.
    QVERIFY(table->item(analysis::kRowGyroBiasFloor, 0)->text().contains("Allan floor"));
    QVERIFY(table->item(analysis::kRowGyroBiasIeee, 0)->text().contains("IEEE"));
    // The plots: 3 axes each, every one with its curve and at least the -1/2 line.
    QVERIFY(view->gyroPlot()->curves().size() >= 6);
    QVERIFY(view->accPlot()->curves().size() >= 6);

    // Exports: the JSON equals the headless one's table; the tuning file loads.
    QString error;
    const QString gui_json = dir.filePath("gui.json"), gui_tuning = dir.filePath("gui.tuning");
    QVERIFY2(view->exportJson(gui_json, &error), qPrintable(error));
    QVERIFY2(view->exportTuning(gui_tuning, &error), qPrintable(error));
    QFile g(gui_json);
    QVERIFY(g.open(QIODevice::ReadOnly));
    QCOMPARE(QJsonDocument::fromJson(g.readAll())["datasheet_comparison"].toArray(), rows);
    const analysis::NoiseTuningParse tuning = analysis::loadNoiseTuning(gui_tuning.toStdString());
    QVERIFY2(tuning.ok, tuning.error.c_str());
    QCOMPARE(tuning.tuning.sample_rate_hz, view->result()->tuning.sample_rate_hz);
    // Exports that cannot be written: the error dialog with the reason, the previous file kept.
    const auto reportedSaved = [&] {
      return view->statusText().startsWith(QStringLiteral("Saved"));
    };
    test::checkSaveFaults(
        [&](const QString& path) {
          view->exportJsonTo(path);
          return reportedSaved();
        },
        QStringLiteral("noise.json"));
    test::checkSaveFaults(
        [&](const QString& path) {
          view->exportTuningTo(path);
          return reportedSaved();
        },
        QStringLiteral("imu.tuning"));

    view->resize(1200, 820);
    QTest::qWait(300);
    test::screenshot(view, QStringLiteral("characterisation_view"));
  }
};

QTEST_MAIN(CharacterisationViewTest)
#include "characterisation_view_test.moc"
