// The main window wired to the real worker thread (simulated device -> wire bytes -> decoder ->
// FusionPipeline -> FusionFrames -> plots): connect, run 5 s, the plotted last quaternion is the
// worker's last output; disconnect and reconnect; the parameters panel reconfigures the worker.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QtTest/QtTest>

#include <optional>

#include "gui_test_support.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/connection_bar.hpp"
#include "ui/panels/parameters_panel.hpp"
#include "ui/panels/status_panel.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/views/quaternion_dcm_view.hpp"
#include "ui/worker/frame_conversion.hpp"
#include "ui/worker/worker_thread.hpp"

using namespace sins::ui;

namespace {

// Collects what the worker reports, delivered in the test's (UI) thread.
struct Observer {
  std::optional<sins::pipeline::FusionSample> last;
  std::optional<AppliedParams> applied;
  std::optional<LinkStatus> status;
  ConnectionState state = ConnectionState::kDisconnected;
  int disconnected = 0;
  QObject context;

  void watch(FusionWorker* worker) {
    QObject::connect(worker, &FusionWorker::lastOutput, &context,
                     [this](const sins::pipeline::FusionSample& s) { last = s; });
    QObject::connect(worker, &FusionWorker::settingsApplied, &context,
                     [this](const AppliedParams& a) { applied = a; });
    QObject::connect(worker, &FusionWorker::linkStatus, &context,
                     [this](const LinkStatus& s) { status = s; });
    QObject::connect(worker, &FusionWorker::connectionState, &context,
                     [this](ConnectionState s, const QString&) {
                       state = s;
                       if (s == ConnectionState::kDisconnected)
                         ++disconnected;
                     });
  }
};

/// The main window attached to a real worker thread, shown, with an observer on the worker.
struct LiveWindow {
  MainWindow window;
  WorkerThread worker;  // after the window: destroyed (thread stopped) before it
  Observer seen;

  LiveWindow() {
    worker.attach(&window);
    seen.watch(worker.worker());
    window.show();
  }
};

}  // namespace

class MainWindowWorkerTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void runsTheSimulatedDeviceAndPlotsTheWorkersLastOutput() {
    LiveWindow live;
    MainWindow& window = live.window;
    const Observer& seen = live.seen;
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ConnectionBar* bar = window.connectionBar();
    QCOMPARE(bar->sourceCombo()->currentText(), QStringLiteral("Simulated device"));
    bar->scenarioCombo()->setCurrentIndex(bar->scenarioCombo()->findText("chair-circle"));
    QTest::mouseClick(bar->connectButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(seen.state, ConnectionState::kConnected, 3000);
    QTest::qWait(5000);
    QVERIFY(seen.status.has_value());
    QVERIFY2(seen.status->imu_rate_hz > 150.0 && seen.status->imu_rate_hz < 250.0,
             qPrintable(QString::number(seen.status->imu_rate_hz)));  // 200 Hz device
    QCOMPARE(seen.status->crc_errors, 0LL);
    QCOMPARE(seen.status->lost_samples, 0LL);
    QVERIFY(window.statusPanel()->text().contains(QStringLiteral("worker CPU")));

    // Disconnect: the worker sends its last frames and output before the state.
    QTest::mouseClick(bar->connectButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(seen.disconnected, 1, 3000);
    QCOMPARE(bar->connectButton()->text(), QStringLiteral("Connect"));
    QVERIFY(seen.last.has_value());
    QVERIFY2(window.framesReceived() > 800, qPrintable(QString::number(window.framesReceived())));
    QTest::qWait(150);  // the plots' 30 Hz redraw
    auto* q_plot = window.quaternionView()->quaternionPlot();
    const auto& q = seen.last->ahrs.q_nav_body;
    const double expected[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 4; ++k)
      QCOMPARE(*q_plot->plottedLastValue(k), double(float(expected[k])));
    QVERIFY(seen.last->ahrs.aligned);  // chair-circle rests 3 s first: the AHRS aligned
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        QCOMPARE(*window.quaternionView()->dcmPlot(r, c)->plottedLastValue(0),
                 double(float(seen.last->ahrs.C_nav_body(r, c))));
    const long long frames_before = window.framesReceived();

    // Reconnect: a new session starts (views cleared) and data flows again.
    QTest::mouseClick(bar->connectButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(seen.state, ConnectionState::kConnected, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(window.framesReceived() > 50, 3000);
    QVERIFY(window.framesReceived() < frames_before);
    QTest::mouseClick(bar->connectButton(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(seen.disconnected, 2, 3000);
  }

  void parametersPanelReconfiguresTheWorker() {
    LiveWindow live;
    MainWindow& window = live.window;
    const Observer& seen = live.seen;
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ParametersPanel* panel = window.parametersPanel();
    panel->accGateSpin()->setValue(0.8);
    QTRY_VERIFY_WITH_TIMEOUT(seen.applied.has_value(), 2000);
    QCOMPARE(seen.applied->acc_norm_tolerance_m_s2, 0.8);
    // The panel's default mode is the pipeline's (and the headless fuse's): mekf.
    QCOMPARE(seen.applied->ahrs_mode, QStringLiteral("mekf"));
    QCOMPARE(toPipelineParams(FusionSettings{}).ahrs.mode, sins::ahrs::AhrsParams{}.mode);
    panel->ahrsModeCombo()->setCurrentIndex(panel->ahrsModeCombo()->findData(int(AhrsMode::kSeed)));
    QTRY_COMPARE_WITH_TIMEOUT(seen.applied->ahrs_mode, QStringLiteral("seed"), 2000);
    panel->frameCombo()->setCurrentIndex(panel->frameCombo()->findData(int(NavFrameChoice::kNed)));
    QTRY_COMPARE_WITH_TIMEOUT(seen.applied->nav_frame, QStringLiteral("ned"), 2000);
    QCOMPARE(seen.applied->acc_norm_tolerance_m_s2, 0.8);  // earlier changes kept
    const quint64 reinits = seen.applied->reinitialisations;
    QVERIFY(reinits >= 1);  // the frame change re-initialised the pipeline
    for (QPushButton* b : panel->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Re-initialise here"))
        b->click();
    QTRY_COMPARE_WITH_TIMEOUT(seen.applied->reinitialisations, reinits + 1, 2000);
  }
};

QTEST_MAIN(MainWindowWorkerTest)
#include "main_window_worker_test.moc"
