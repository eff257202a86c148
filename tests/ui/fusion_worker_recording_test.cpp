// Fault: the disk fills up (here: the process file size limit, SIGXFSZ ignored, so write(2) fails
// with EFBIG as on a full disk) while the worker records the simulated device's stream.
// Expected: the user is told why, with the file and the byte it got to (connectionState detail,
// shown in the status bar); the recording stops, no partial file is left (docs/headless.md) and
// acquisition and fusion go on.
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <sys/resource.h>

#include <csignal>
#include <optional>

#include "gui_test_support.hpp"
#include "ui/worker/fusion_worker.hpp"

using namespace sins::ui;

class FusionWorkerRecordingTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::isolateSettings(); }

  void diskFullWhileRecordingIsShownWithTheReasonAndAcquisitionGoesOn() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("full.sinsrec"));
    WorkerOptions options;
    options.sim_speed = 8.0;  // 1600 samples/s of device time: the limit is reached in ~1 s
    FusionWorker worker(options);
    QStringList details;
    ConnectionState state = ConnectionState::kDisconnected;
    connect(&worker, &FusionWorker::connectionState, this,
            [&](ConnectionState s, const QString& detail) {
              state = s;
              details << detail;
            });
    std::optional<LinkStatus> status;
    connect(&worker, &FusionWorker::linkStatus, this, [&](const LinkStatus& s) { status = s; });
    long long outputs = 0;
    connect(&worker, &FusionWorker::lastOutput, this,
            [&](const sins::pipeline::FusionSample&) { ++outputs; });

    ConnectionRequest request;
    request.kind = SourceKind::kSimulatedDevice;
    request.scenario = QStringLiteral("static");
    worker.connectSource(request);
    QTRY_COMPARE_WITH_TIMEOUT(state, ConnectionState::kConnected, 5000);

    constexpr rlim_t kLimit = 32 * 1024;
    struct rlimit old_limit {};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &old_limit), 0);
    struct rlimit limit = old_limit;
    limit.rlim_cur = kLimit;
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &limit), 0);
    worker.record(path);
    const auto failed = [&] {
      return !details.filter(QStringLiteral("recording failed")).isEmpty();
    };
    QTRY_VERIFY_WITH_TIMEOUT(failed(), 20000);
    setrlimit(RLIMIT_FSIZE, &old_limit);
    std::signal(SIGXFSZ, old_handler);

    const QString shown = details.filter(QStringLiteral("recording failed")).first();
    const QString head =
        QStringLiteral("recording failed: cannot write '%1': write stopped at byte ").arg(path);
    QVERIFY2(shown.startsWith(head), qPrintable(shown));
    QVERIFY2(shown.endsWith(QStringLiteral(": File too large; no file was created")),
             qPrintable(shown));
    const qint64 reached = shown.mid(head.size()).section(QLatin1Char(':'), 0, 0).toLongLong();
    QVERIFY2(reached > 0 && reached <= static_cast<qint64>(kLimit), qPrintable(shown));
    QVERIFY(!QFileInfo::exists(path));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList());
    QCOMPARE(state, ConnectionState::kConnected);  // acquisition is not affected

    // Acquisition and fusion go on; the status says it no longer records.
    const long long outputs_at_failure = outputs;
    status.reset();
    QTRY_VERIFY_WITH_TIMEOUT(status.has_value(), 3000);
    QVERIFY(!status->recording);
    QVERIFY2(status->imu_rate_hz > 100.0, qPrintable(QString::number(status->imu_rate_hz)));
    QVERIFY(outputs > outputs_at_failure);
    worker.shutdown();
  }
};

QTEST_GUILESS_MAIN(FusionWorkerRecordingTest)
#include "fusion_worker_recording_test.moc"
